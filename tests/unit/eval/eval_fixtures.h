// Test helpers for the evaluation runner: hand-built straight-line scenes written to a scene
// cache, and a fake Predictor that returns the known truth shifted sideways.
//
// StraightScene(id, lane_y, agents): `agents` agents on parallel lanes y = lane_y + 4 a, driving
// along +x at kSpeed m/s; kHistory history steps ending at x = 0 (t = 0) and kFuture future steps
// x = kSpeed (j + 1) dt. Every agent is a target and evaluated; the truth map has one road edge
// 3 m to the right of the first lane.
// ShiftingPredictor: for every output agent and each of request.num_modes modes, the truth
// position of step j shifted by offset(scene id, j) metres in +y, heading 0, equal
// probabilities; fails the scenes named in `failures` with their status.
// UniqueTempPath(name): tests/unit/testing/unique_test_path.h (unique per test and process,
// removed when the test ends).
#ifndef TRAJBENCH_TESTS_UNIT_EVAL_EVAL_FIXTURES_H_
#define TRAJBENCH_TESTS_UNIT_EVAL_EVAL_FIXTURES_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/cache/scene_cache_writer.h"
#include "datasets/homogenize/task.h"
#include "server/predictor/predictor.h"
#include "tests/unit/testing/unique_test_path.h"

namespace trajbench::eval::testing {

inline std::string UniqueTempPath(const std::string& name) {
  return trajbench::test_paths::UniqueTestPath(name);
}

inline constexpr int kHistory = 5;
inline constexpr int kFuture = 6;
inline constexpr double kDt = 0.1;
inline constexpr double kSpeed = 10.0;

inline scene::Scene StraightScene(const std::string& id, double lane_y, int agents = 1) {
  scene::Scene scene;
  scene.input.scene_id = id;
  scene.input.source = scene::DatasetId::kArgoverse2;
  scene.input.dt = kDt;
  scene.input.current_step = kHistory - 1;
  scene.input.num_history_steps = kHistory;
  scene.truth.num_future_steps = kFuture;
  for (int a = 0; a < agents; ++a) {
    const double y = lane_y + 4.0 * a;
    scene::AgentHistory history;
    history.id = 100 + a;
    history.native_id = std::to_string(100 + a);
    history.type = scene::AgentType::kVehicle;
    history.positions = scene::StepPoints(kHistory, 2);
    history.velocities = scene::StepPoints(kHistory, 2);
    history.headings = Eigen::VectorXd::Zero(kHistory);
    history.valid = scene::StepMask::Constant(kHistory, true);
    for (int i = 0; i < kHistory; ++i) {
      history.positions.row(i) << kSpeed * (i - kHistory + 1) * kDt, y;
      history.velocities.row(i) << kSpeed, 0.0;
    }
    scene::AgentFuture future;
    future.positions = scene::StepPoints(kFuture, 2);
    future.velocities = scene::StepPoints(kFuture, 2);
    future.headings = Eigen::VectorXd::Zero(kFuture);
    future.valid = scene::StepMask::Constant(kFuture, true);
    for (int j = 0; j < kFuture; ++j) {
      future.positions.row(j) << kSpeed * (j + 1) * kDt, y;
      future.velocities.row(j) << kSpeed, 0.0;
    }
    future.length = 4.5;
    future.width = 2.0;
    future.height = 1.5;
    scene.input.agents.push_back(history);
    scene.truth.agents.push_back(future);
    scene.input.target_agents.push_back(a);
    scene.truth.evaluated_agents.push_back(a);
  }
  scene::MapElement edge;
  edge.id = 1;
  edge.type = scene::MapElementType::kRoadEdge;
  edge.polyline = scene::Polyline({{-50.0, lane_y - 3.0}, {50.0, lane_y - 3.0}});
  scene.truth.map.road_edges.push_back(edge);
  return scene;
}

// Writes `scenes` to a cache at `path` for `task` and returns the path.
inline std::string WriteCache(const std::string& path, homogenize::Task task,
                              const std::vector<scene::Scene>& scenes) {
  cache::CacheHeader header;
  header.protocol = "test";
  header.task = homogenize::TaskName(task);
  header.split = "val";
  header.num_history_steps = kHistory;
  header.horizon_steps = kFuture;
  auto writer = cache::SceneCacheWriter::Create(path, header);
  EXPECT_TRUE(writer.ok()) << writer.status();
  for (const scene::Scene& scene : scenes) {
    const absl::Status appended = (*writer)->Append(scene);
    EXPECT_TRUE(appended.ok()) << appended;
  }
  const absl::Status finished = (*writer)->Finish();
  EXPECT_TRUE(finished.ok()) << finished;
  return path;
}

class ShiftingPredictor : public predictor::Predictor {
 public:
  using Offset = std::function<double(const std::string& scene_id, int step)>;

  ShiftingPredictor(const std::vector<scene::Scene>& scenes, Offset offset,
                    std::map<std::string, absl::Status> failures = {})
      : offset_(std::move(offset)), failures_(std::move(failures)) {
    for (const scene::Scene& scene : scenes) truth_[scene.input.scene_id] = scene.truth;
    info_.name = "shifting";
    info_.version = "1";
    info_.marginal = true;
    info_.joint = true;
    info_.sim_agents = true;
    info_.num_modes = 6;
    info_.thread_safe = true;
    info_.isolation = "inprocess";
  }

  const predictor::PredictorInfo& info() const override { return info_; }

  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override {
    if (auto it = failures_.find(input.scene_id); it != failures_.end()) return it->second;
    const scene::SceneTruth& truth = truth_.at(input.scene_id);
    metrics::Prediction prediction;
    prediction.agents = request.output_agents;
    prediction.num_modes = request.num_modes;
    prediction.num_steps = request.horizon_steps;
    prediction.values.resize(static_cast<size_t>(request.num_modes) * request.output_agents.size() *
                             request.horizon_steps * metrics::kPredictionChannels);
    prediction.probabilities.assign(static_cast<size_t>(request.num_modes),
                                    1.0 / request.num_modes);
    for (int m = 0; m < request.num_modes; ++m) {
      for (size_t a = 0; a < request.output_agents.size(); ++a) {
        const scene::AgentFuture& future =
            truth.agents[static_cast<size_t>(request.output_agents[a])];
        for (int j = 0; j < request.horizon_steps; ++j) {
          const size_t at = prediction.Index(m, static_cast<int>(a), j);
          prediction.values[at] = future.positions(j, 0);
          prediction.values[at + 1] = future.positions(j, 1) + offset_(input.scene_id, j);
          prediction.values[at + 2] = 0.0;
        }
      }
    }
    return prediction;
  }

 private:
  predictor::PredictorInfo info_;
  Offset offset_;
  std::map<std::string, absl::Status> failures_;
  std::map<std::string, scene::SceneTruth> truth_;
};

}  // namespace trajbench::eval::testing

#endif  // TRAJBENCH_TESTS_UNIT_EVAL_EVAL_FIXTURES_H_
