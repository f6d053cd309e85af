// constant_velocity vs lane_follow on synthetic homogenized scenes (datasets/synthetic +
// homogenize, flattened into the plugin view by server/plugin_host/scene_view.h). Synthetic agents
// follow lane paths with speed profiles, so the map-aware baseline (and the 6-mode poly_kalman)
// must have a lower mean minFDE than constant velocity's single mode, computed here against
// SceneTruth at the target's last valid future step.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "datasets/homogenize/homogenizer.h"
#include "datasets/synthetic/scene_generator.h"
#include "server/plugin_host/scene_view.h"
#include "tests/unit/plugins/plugin_test_support.h"

namespace trajbench::plugin_test {
namespace {

constexpr int kScenes = 24;

// min over modes of the distance to the truth at the target's last valid future step; NaN when
// the target has no valid future step.
double MinFde(const Call& call, const scene::AgentFuture& future) {
  int last = static_cast<int>(future.valid.size()) - 1;
  while (last >= 0 && !future.valid(last)) --last;
  if (last < 0) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector2d truth = future.positions.row(last).transpose();
  double best = std::numeric_limits<double>::infinity();
  for (int m = 0; m < call.num_modes(); ++m) {
    best = std::min(best, (call.Position(m, 0, last) - truth).norm());
  }
  return best;
}

class SyntheticScenesTest : public ::testing::TestWithParam<synthetic::Domain> {};

TEST_P(SyntheticScenesTest, LaneFollowBeatsConstantVelocityOnMinFde) {
  LoadedPlugin constant_velocity(CONSTANT_VELOCITY_PATH, "{}");
  LoadedPlugin lane_follow(LANE_FOLLOW_PATH, "{}");
  LoadedPlugin poly_kalman(POLY_KALMAN_PATH, "{}");
  ASSERT_TRUE(poly_kalman.ok()) << poly_kalman.error();
  ASSERT_TRUE(constant_velocity.ok()) << constant_velocity.error();
  ASSERT_TRUE(lane_follow.ok()) << lane_follow.error();
  synthetic::SyntheticOptions options;
  options.domain = GetParam();
  double cv_sum = 0.0;
  double lf_sum = 0.0;
  double pk_sum = 0.0;
  int evaluated = 0;
  std::vector<uint8_t> buffer;
  for (int index = 0; index < kScenes; ++index) {
    const absl::StatusOr<scene::RawScene> raw = synthetic::GenerateScene(options, index);
    ASSERT_TRUE(raw.ok()) << raw.status();
    const absl::StatusOr<homogenize::HomogenizeOutcome> outcome =
        homogenize::Homogenize(*raw, homogenize::HomogenizeOptions{});
    ASSERT_TRUE(outcome.ok()) << outcome.status();
    if (!outcome->scene.has_value()) continue;
    const scene::Scene& scene = *outcome->scene;
    ASSERT_TRUE(plugin_host::FlattenScene(scene.input, &buffer).ok());
    trajbench_scene_input view{};
    view.struct_size = sizeof(view);
    ASSERT_TRUE(plugin_host::ViewFlatScene(buffer, &view).ok());
    const int target = scene.input.target_agents.at(0);
    const int horizon = scene.truth.num_future_steps;
    Call cv_call(TRAJBENCH_TASK_MARGINAL, horizon, scene.input.dt, 6, {target});
    Call lf_call(TRAJBENCH_TASK_MARGINAL, horizon, scene.input.dt, 6, {target});
    ASSERT_EQ(cv_call.Run(constant_velocity, view), TRAJBENCH_OK) << cv_call.message();
    Call pk_call(TRAJBENCH_TASK_MARGINAL, horizon, scene.input.dt, 6, {target});
    ASSERT_EQ(lf_call.Run(lane_follow, view), TRAJBENCH_OK) << lf_call.message();
    ASSERT_EQ(pk_call.Run(poly_kalman, view), TRAJBENCH_OK) << pk_call.message();
    ASSERT_TRUE(lf_call.AllWrittenFinite()) << scene.input.scene_id;
    const double cv_fde = MinFde(cv_call, scene.truth.agents.at(target));
    const double lf_fde = MinFde(lf_call, scene.truth.agents.at(target));
    const double pk_fde = MinFde(pk_call, scene.truth.agents.at(target));
    if (std::isnan(cv_fde) || std::isnan(lf_fde) || std::isnan(pk_fde)) continue;
    cv_sum += cv_fde;
    lf_sum += lf_fde;
    pk_sum += pk_fde;
    ++evaluated;
  }
  ASSERT_GT(evaluated, kScenes / 2);
  RecordProperty("constant_velocity_mean_min_fde", std::to_string(cv_sum / evaluated));
  RecordProperty("lane_follow_mean_min_fde6", std::to_string(lf_sum / evaluated));
  RecordProperty("poly_kalman_mean_min_fde6", std::to_string(pk_sum / evaluated));
  EXPECT_LT(lf_sum / evaluated, cv_sum / evaluated)
      << "over " << evaluated << " scenes: lane_follow " << lf_sum / evaluated
      << " m, constant_velocity " << cv_sum / evaluated << " m";
  EXPECT_LT(pk_sum / evaluated, cv_sum / evaluated)
      << "over " << evaluated << " scenes: poly_kalman " << pk_sum / evaluated
      << " m, constant_velocity " << cv_sum / evaluated << " m";
}

// Every baseline on every task it serves, on the same scenes: OK and finite output, for the
// targets (marginal, joint) and for every agent valid at the current step (sim agents, 32
// rollouts).
TEST_P(SyntheticScenesTest, EveryBaselineGivesFiniteOutputOnEveryTask) {
  struct Served {
    const char* path;
    std::vector<uint32_t> tasks;
  };
  const std::vector<Served> plugins = {
      {CONSTANT_VELOCITY_PATH,
       {TRAJBENCH_TASK_MARGINAL, TRAJBENCH_TASK_JOINT, TRAJBENCH_TASK_SIM_AGENTS}},
      {POLY_KALMAN_PATH, {TRAJBENCH_TASK_MARGINAL, TRAJBENCH_TASK_JOINT}},
      {LANE_FOLLOW_PATH, {TRAJBENCH_TASK_MARGINAL, TRAJBENCH_TASK_JOINT}},
      {SIM_SAMPLER_PATH, {TRAJBENCH_TASK_SIM_AGENTS}}};
  synthetic::SyntheticOptions options;
  options.domain = GetParam();
  std::vector<uint8_t> buffer;
  for (int index = 0; index < kScenes / 4; ++index) {
    const absl::StatusOr<scene::RawScene> raw = synthetic::GenerateScene(options, index);
    ASSERT_TRUE(raw.ok()) << raw.status();
    const absl::StatusOr<homogenize::HomogenizeOutcome> outcome =
        homogenize::Homogenize(*raw, homogenize::HomogenizeOptions{});
    ASSERT_TRUE(outcome.ok()) << outcome.status();
    if (!outcome->scene.has_value()) continue;
    const scene::SceneInput& input = outcome->scene->input;
    ASSERT_TRUE(plugin_host::FlattenScene(input, &buffer).ok());
    trajbench_scene_input view{};
    view.struct_size = sizeof(view);
    ASSERT_TRUE(plugin_host::ViewFlatScene(buffer, &view).ok());
    const std::vector<int32_t> targets(input.target_agents.begin(), input.target_agents.end());
    std::vector<int32_t> current;
    for (size_t a = 0; a < input.agents.size(); ++a) {
      if (input.agents[a].valid(input.num_history_steps - 1))
        current.push_back(static_cast<int>(a));
    }
    const int horizon = outcome->scene->truth.num_future_steps;
    for (const Served& served : plugins) {
      LoadedPlugin plugin(served.path, "{}");
      ASSERT_TRUE(plugin.ok()) << plugin.error();
      for (uint32_t task : served.tasks) {
        const bool sim = task == TRAJBENCH_TASK_SIM_AGENTS;
        Call call(task, horizon, input.dt, sim ? 32 : 6, sim ? current : targets, 5);
        ASSERT_EQ(call.Run(plugin, view), TRAJBENCH_OK)
            << served.path << " task " << task << ": " << call.message();
        EXPECT_TRUE(call.AllWrittenFinite()) << served.path << " task " << task;
        double sum = 0.0;
        for (int m = 0; m < call.num_modes(); ++m) sum += call.probability(m);
        EXPECT_NEAR(sum, 1.0, 1e-9) << served.path << " task " << task;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Domains, SyntheticScenesTest,
                         ::testing::Values(synthetic::Domain::kA2, synthetic::Domain::kWo));

}  // namespace
}  // namespace trajbench::plugin_test
