#include "server/scoring/cache_truth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_submission.h"
#include "datasets/cache/scene_cache_writer.h"
#include "datasets/homogenize/homogenizer.h"
#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/metrics/realism/sim_agents_inputs.h"
#include "server/scoring/a2_score.h"
#include "server/scoring/score_pipeline.h"

namespace trajbench::scoring {
namespace {

using ::testing::HasSubstr;

// The real samples (../shared/data/*/SOURCES.md).
constexpr char kA2Dir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";
constexpr char kWoScenario[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

// A cache of the one scene `raw` homogenized for `task` at `horizon` steps.
std::string WriteCache(const scene::RawScene& raw, homogenize::Task task, int horizon,
                       const std::string& name, scene::Scene* scene) {
  homogenize::HomogenizeOptions options;
  options.task = task;
  options.horizon_steps = horizon;
  absl::StatusOr<homogenize::HomogenizeOutcome> outcome = homogenize::Homogenize(raw, options);
  EXPECT_TRUE(outcome.ok() && outcome->scene.has_value());
  *scene = *outcome->scene;
  cache::CacheHeader header;
  header.task = homogenize::TaskName(task);
  header.source = raw.dataset;
  header.num_history_steps = 50;
  header.horizon_steps = horizon;
  const std::string path = TempPath(name);
  auto writer = cache::SceneCacheWriter::Create(path, header);
  EXPECT_TRUE(writer.ok()) << writer.status();
  EXPECT_TRUE((*writer)->Append(*scene).ok());
  EXPECT_TRUE((*writer)->Finish().ok());
  return path;
}

TEST(CacheTruthTest, RecognisesCachesAndRefusesDuplicates) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  auto raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();
  scene::Scene scene;
  const std::string a =
      WriteCache(*raw, homogenize::Task::kMarginal, 60, "truth_a.tbscache", &scene);
  const std::string b =
      WriteCache(*raw, homogenize::Task::kMarginal, 60, "truth_b.tbscache", &scene);
  EXPECT_TRUE(IsSceneCacheFile(a));
  EXPECT_FALSE(IsSceneCacheFile(kA2Dir));
  auto truth = CacheTruth::Open({a});
  ASSERT_TRUE(truth.ok()) << truth.status();
  EXPECT_EQ(truth->size(), 1);
  EXPECT_EQ(truth->horizon_steps(), 60);
  EXPECT_TRUE(truth->Contains(raw->scenario_id));
  EXPECT_EQ(truth->Read("nope").status().code(), absl::StatusCode::kNotFound);
  const absl::Status twice = CacheTruth::Open({a, b}).status();
  EXPECT_THAT(std::string(twice.message()), HasSubstr("is in two caches"));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

// A2 forecast against a cache: world 0 = the cached future of the target, world 1 = 5 m off.
TEST(CacheTruthTest, ScoresAnA2ForecastAgainstACache) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  auto raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();
  scene::Scene scene;
  const std::string cache =
      WriteCache(*raw, homogenize::Task::kMarginal, 60, "a2_truth.tbscache", &scene);
  const int target = scene.input.target_agents.front();
  argoverse2::A2ScenarioForecast forecast;
  forecast.scenario_id = raw->scenario_id;
  forecast.probabilities = {0.3, 0.7};
  argoverse2::A2TrackForecast track;
  track.track_id = scene.input.agents[target].native_id;
  for (const double shift : {0.0, 1.0}) {
    std::vector<double> x, y;
    for (int t = 0; t < 60; ++t) {
      x.push_back(scene.truth.agents[target].positions(t, 0) + 3.0 * shift);
      y.push_back(scene.truth.agents[target].positions(t, 1) + 4.0 * shift);
    }
    track.x.push_back(x);
    track.y.push_back(y);
  }
  forecast.tracks.push_back(track);
  const std::string submission = TempPath("a2_cache_submission.parquet");
  ASSERT_TRUE(argoverse2::WriteA2Submission({{forecast}}, submission).ok());

  ScoreOptions options;
  options.format = ScoreFormat::kArgoverse2;
  options.truth_paths = {cache};
  options.submission_paths = {submission};
  absl::StatusOr<ScoreResult> result = RunScore(options);
  std::remove(cache.c_str());
  std::remove(submission.c_str());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_NEAR(result->metrics.at("minFDE6"), 0.0, 1e-9);
  EXPECT_NEAR(result->metrics.at("minADE1"), 5.0, 1e-9);
}

// Sim Agents rollouts in the homogenized protocol (WO re-split at step 49, 41 steps) replaying
// the logged future: every logged-valid step is exact, so minADE is 0.
TEST(CacheTruthTest, ScoresHomogenizedSimAgentsRolloutsAgainstACache) {
  if (!std::filesystem::exists(kWoScenario)) GTEST_SKIP() << "skipped: the WO sample is absent";
  auto raws = waymo::ReadWoScenarioFile(kWoScenario);
  ASSERT_TRUE(raws.ok()) << raws.status();
  scene::Scene scene;
  const std::string cache =
      WriteCache(raws->front(), homogenize::Task::kSimAgents, 41, "wo_truth.tbscache", &scene);
  auto log = metrics::SimAgentsLogFromScene(scene);
  ASSERT_TRUE(log.ok()) << log.status();
  waymo::SimAgentsSubmission submission;
  submission.submission_type = 1;
  waymo::SimAgentsScenarioRollouts rollouts;
  rollouts.scenario_id = scene.input.scene_id;
  for (int r = 0; r < 32; ++r) {
    waymo::SimAgentsJointScene joint;
    for (const metrics::SimAgentsObject& object : log->objects) {
      waymo::SimAgentsTrajectory trajectory;
      trajectory.object_id = static_cast<int32_t>(object.id);
      for (int t = log->current_step + 1; t < log->num_steps(); ++t) {
        trajectory.x.push_back(object.x[t]);
        trajectory.y.push_back(object.y[t]);
        trajectory.z.push_back(object.z[t]);
        trajectory.heading.push_back(object.heading[t]);
      }
      joint.trajectories.push_back(trajectory);
    }
    rollouts.joint_scenes.push_back(joint);
  }
  submission.scenario_rollouts.push_back(rollouts);
  const std::string path = TempPath("wo_cache_submission.binproto");
  {
    std::ofstream out(path, std::ios::binary);
    const std::string bytes = waymo::EncodeSimAgentsSubmission(submission);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  ScoreOptions options;
  options.format = ScoreFormat::kWaymoSimAgents;
  options.truth_paths = {cache};
  options.submission_paths = {path};
  absl::StatusOr<ScoreResult> result = RunScore(options);
  std::remove(path.c_str());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->scenarios, 1);
  EXPECT_EQ(result->metrics.at("min_average_displacement_error"), 0.0);
  EXPECT_GT(result->metrics.at("metametric"), 0.0);
  EXPECT_LE(result->metrics.at("metametric"), 1.0);

  options.format = ScoreFormat::kWaymoMotion;
  EXPECT_THAT(std::string(RunScore(options).status().message()), HasSubstr("not scene caches"));
  std::remove(cache.c_str());
}

}  // namespace
}  // namespace trajbench::scoring
