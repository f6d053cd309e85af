// Hand-built scenes and predictions for the marginal-module tests: agents with one valid history
// step (the current one), futures from explicit point lists, and predictions filled mode by mode.
#ifndef TRAJBENCH_TESTS_UNIT_METRICS_MARGINAL_SCENE_BUILDER_H_
#define TRAJBENCH_TESTS_UNIT_METRICS_MARGINAL_SCENE_BUILDER_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::metrics::test_scenes {

// A scene with `num_agents` agents (ids 100, 101, ...), one history step at the origin with
// heading 0, futures of `num_future_steps` steps all at the origin and valid, 4 x 2 x 1.5 m boxes;
// agent 0 is the target and every agent is evaluated.
inline scene::Scene MakeScene(const std::string& scene_id, int num_agents, int num_future_steps) {
  scene::Scene scene;
  scene.input.scene_id = scene_id;
  scene.input.num_history_steps = 1;
  scene.input.current_step = 0;
  scene.truth.num_future_steps = num_future_steps;
  for (int i = 0; i < num_agents; ++i) {
    scene::AgentHistory history;
    history.id = 100 + i;
    history.positions = scene::StepPoints::Zero(1, 2);
    history.velocities = scene::StepPoints::Zero(1, 2);
    history.headings = Eigen::VectorXd::Zero(1);
    history.valid = scene::StepMask::Constant(1, true);
    scene.input.agents.push_back(history);
    scene::AgentFuture future;
    future.positions = scene::StepPoints::Zero(num_future_steps, 2);
    future.velocities = scene::StepPoints::Zero(num_future_steps, 2);
    future.headings = Eigen::VectorXd::Zero(num_future_steps);
    future.valid = scene::StepMask::Constant(num_future_steps, true);
    future.length = 4.0;
    future.width = 2.0;
    future.height = 1.5;
    scene.truth.agents.push_back(future);
    scene.truth.evaluated_agents.push_back(i);
  }
  scene.input.target_agents = {0};
  return scene;
}

// Sets the future of `agent` to points[t] at step t.
inline void SetFuture(scene::Scene& scene, int agent, const std::vector<Eigen::Vector2d>& points) {
  for (size_t t = 0; t < points.size(); ++t) {
    scene.truth.agents[agent].positions.row(static_cast<Eigen::Index>(t)) = points[t].transpose();
  }
}

// A prediction of `agents` with one mode per probability, every value 0.
inline Prediction MakePrediction(const std::vector<int>& agents, int num_steps,
                                 const std::vector<double>& probabilities) {
  Prediction prediction;
  prediction.agents = agents;
  prediction.num_modes = static_cast<int>(probabilities.size());
  prediction.num_steps = num_steps;
  prediction.probabilities = probabilities;
  prediction.values.assign(static_cast<size_t>(prediction.num_modes) * agents.size() *
                               static_cast<size_t>(num_steps) * kPredictionChannels,
                           0.0);
  return prediction;
}

// Sets the positions of prediction slot `slot` in `mode` to points[t] at step t (heading kept).
inline void SetMode(Prediction& prediction, int mode, int slot,
                    const std::vector<Eigen::Vector2d>& points) {
  for (size_t t = 0; t < points.size(); ++t) {
    const size_t base = prediction.Index(mode, slot, static_cast<int>(t));
    prediction.values[base] = points[t].x();
    prediction.values[base + 1] = points[t].y();
  }
}

// n points (x0 + t dx, y0 + t dy), t = 0 .. n - 1.
inline std::vector<Eigen::Vector2d> Line(int n, double x0, double y0, double dx, double dy) {
  std::vector<Eigen::Vector2d> points;
  for (int t = 0; t < n; ++t) points.emplace_back(x0 + t * dx, y0 + t * dy);
  return points;
}

}  // namespace trajbench::metrics::test_scenes

#endif  // TRAJBENCH_TESTS_UNIT_METRICS_MARGINAL_SCENE_BUILDER_H_
