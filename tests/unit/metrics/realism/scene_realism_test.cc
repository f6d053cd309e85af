#include "server/metrics/realism/scene_realism.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/metrics/realism/sim_agents_inputs.h"

namespace trajbench::metrics {
namespace {

constexpr char kScenarioFile[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";
constexpr char kSubmissionFile[] = "../shared/data/wo/test_submission.binproto";

// Two stationary evaluated vehicles, 2 x 1 boxes at (0, 0) and (10, 0), heading 0, valid at all
// 1 + 1 + 4 steps; the road edge y = -50 runs along +x, so both are on the road (left of it).
SimAgentsLog TwoVehicleLog() {
  SimAgentsLog log;
  log.scenario_id = "two-boxes";
  log.current_step = 1;
  log.num_future_steps = 4;
  for (int o = 0; o < 2; ++o) {
    SimAgentsObject object;
    object.id = o + 1;
    object.type = scene::AgentType::kVehicle;
    object.evaluated = true;
    object.x.assign(6, 10.0f * static_cast<float>(o));
    object.y.assign(6, 0.0f);
    object.z.assign(6, 0.0f);
    object.heading.assign(6, 0.0f);
    object.valid.assign(6, 1);
    object.length = 2.0f;
    object.width = 1.0f;
    object.height = 1.0f;
    log.objects.push_back(object);
  }
  log.road_edges.push_back({Eigen::Vector3f(-100, -50, 0), Eigen::Vector3f(100, -50, 0)});
  return log;
}

// `num_rollouts` copies of the logged future.
SimAgentsRollouts LogReplay(const SimAgentsLog& log, int num_rollouts) {
  SimAgentsRollouts rollouts;
  rollouts.num_rollouts = num_rollouts;
  rollouts.num_objects = log.num_objects();
  rollouts.num_future_steps = log.num_future_steps;
  const size_t values = static_cast<size_t>(num_rollouts) * static_cast<size_t>(log.num_objects()) *
                        static_cast<size_t>(log.num_future_steps);
  rollouts.x.resize(values);
  rollouts.y.resize(values);
  rollouts.z.resize(values);
  rollouts.heading.resize(values);
  for (int r = 0; r < num_rollouts; ++r) {
    for (int o = 0; o < log.num_objects(); ++o) {
      const SimAgentsObject& object = log.objects[static_cast<size_t>(o)];
      for (int t = 0; t < log.num_future_steps; ++t) {
        const size_t i = rollouts.Index(r, o, t);
        const size_t step = static_cast<size_t>(log.current_step + 1 + t);
        rollouts.x[i] = object.x[step];
        rollouts.y[i] = object.y[step];
        rollouts.z[i] = object.z[step];
        rollouts.heading[i] = object.heading[step];
      }
    }
  }
  return rollouts;
}

// Rollout 0: object 0 leaves the road at future step 2 (y = -100). Rollout 1: object 1 sits on
// object 0 at future step 1 (x = 0.5: the rounded cores overlap), a collision of both.
// Rates: collision 2 of 4 (rollout, object) pairs, offroad 1 of 4. The log has neither, so the
// collision likelihood is exp(mean over both objects of log p(F)) with 1 of 2 samples F for each:
// (1 + 0.001) / (2 + 0.002) = 0.5; offroad: object 0 has 1 of 2 F (0.5), object 1 2 of 2
// ((2.001) / 2.002) -> sqrt(0.5 x 2.001 / 2.002).
TEST(ScoreSceneRealismTest, CollisionAndOffroadRatesOnTwoBoxes) {
  const SimAgentsLog log = TwoVehicleLog();
  SimAgentsRollouts rollouts = LogReplay(log, 2);
  rollouts.y[rollouts.Index(0, 0, 2)] = -100.0f;
  rollouts.x[rollouts.Index(1, 1, 1)] = 0.5f;
  const absl::StatusOr<RealismConfig> config = RealismConfigByName("2025");
  ASSERT_TRUE(config.ok()) << config.status();
  const absl::StatusOr<SceneRealism> realism = ScoreSceneRealism(log, rollouts, *config);
  ASSERT_TRUE(realism.ok()) << realism.status();
  EXPECT_EQ(realism->scenario_id, "two-boxes");
  EXPECT_FLOAT_EQ(realism->simulated_collision_rate, 0.5f);
  EXPECT_FLOAT_EQ(realism->simulated_offroad_rate, 0.25f);
  EXPECT_NEAR(realism->collision_indication_likelihood, 0.5, 1e-6);
  EXPECT_NEAR(realism->offroad_indication_likelihood, std::sqrt(0.5 * 2.001 / 2.002), 1e-6);
  // Rollout 0 moves object 0 by 100 m at one of 6 valid steps: ADE 100 / 6 for it, 0 for
  // object 1 (mean 50 / 6); rollout 1 moves object 1 by 9.5 m once: mean 9.5 / 12.
  EXPECT_NEAR(realism->min_average_displacement_error, 9.5 / 12.0, 1e-5);
  EXPECT_NEAR(realism->average_displacement_error, (100.0 / 6.0 + 9.5 / 6.0) / 4.0, 1e-5);
  // No signals: every traffic-light flag is F in log and rollouts: (2 + 0.001) / 2.002.
  EXPECT_NEAR(realism->traffic_light_violation_likelihood, 2.001 / 2.002, 1e-6);
  EXPECT_FLOAT_EQ(realism->simulated_traffic_light_violation_rate, 0.0f);
}

TEST(ScoreSceneRealismTest, TimeToCollisionWithoutVehiclesIsNan) {
  SimAgentsLog log = TwoVehicleLog();
  for (SimAgentsObject& object : log.objects) object.type = scene::AgentType::kPedestrian;
  RealismConfig config = *RealismConfigByName("2024");
  const absl::StatusOr<SceneRealism> realism = ScoreSceneRealism(log, LogReplay(log, 2), config);
  ASSERT_TRUE(realism.ok()) << realism.status();
  EXPECT_TRUE(std::isnan(realism->time_to_collision_likelihood));
  EXPECT_TRUE(std::isnan(realism->metametric));
  // Weight 0 in 2024: the NaN traffic-light likelihood (no vehicle) does not reach the buckets.
  EXPECT_TRUE(std::isnan(realism->traffic_light_violation_likelihood));
  EXPECT_FALSE(std::isnan(realism->map_based_metrics));
  const SceneMetrics metrics = RealismToSceneMetrics(*realism);
  EXPECT_EQ(metrics.values.count("time_to_collision_likelihood"), 0u);
  EXPECT_EQ(metrics.values.count("metametric"), 0u);
  ASSERT_EQ(metrics.values.count("linear_speed_likelihood"), 1u);
  config.time_to_collision_vehicles_only = false;
  const absl::StatusOr<SceneRealism> every_object =
      ScoreSceneRealism(log, LogReplay(log, 2), config);
  ASSERT_TRUE(every_object.ok()) << every_object.status();
  EXPECT_FALSE(std::isnan(every_object->time_to_collision_likelihood));
}

TEST(ScoreSceneRealismTest, BadRolloutsAreInvalid) {
  const SimAgentsLog log = TwoVehicleLog();
  SimAgentsRollouts rollouts = LogReplay(log, 2);
  rollouts.heading[rollouts.Index(1, 1, 3)] = std::nanf("");
  const absl::StatusOr<SceneRealism> realism =
      ScoreSceneRealism(log, rollouts, *RealismConfigByName("2024"));
  ASSERT_EQ(realism.status().code(), absl::StatusCode::kInvalidArgument);
  for (const char* part : {"two-boxes", "rollout 1", "object 2", "step 3", "heading"}) {
    EXPECT_NE(realism.status().message().find(part), std::string_view::npos)
        << part << " not in " << realism.status();
  }
  RealismConfig bad = *RealismConfigByName("2024");
  bad.linear_speed.bins = 0;
  EXPECT_EQ(ScoreSceneRealism(log, LogReplay(log, 2), bad).status().code(),
            absl::StatusCode::kInvalidArgument);
}

class RealSubmissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kScenarioFile) || !std::filesystem::exists(kSubmissionFile)) {
      GTEST_SKIP() << "skipped: the real WO scenario / submission files are absent ("
                   << kScenarioFile << ", " << kSubmissionFile << ")";
    }
    absl::StatusOr<std::vector<scene::RawScene>> scenes = waymo::ReadWoScenarioFile(kScenarioFile);
    ASSERT_TRUE(scenes.ok()) << scenes.status();
    ASSERT_EQ(scenes->size(), 1u);
    absl::StatusOr<SimAgentsLog> log = SimAgentsLogFromRawScene(scenes->front(), 10, 80);
    ASSERT_TRUE(log.ok()) << log.status();
    log_ = *std::move(log);
    absl::StatusOr<waymo::SimAgentsSubmission> submission =
        waymo::ReadSimAgentsSubmission(kSubmissionFile);
    ASSERT_TRUE(submission.ok()) << submission.status();
    ASSERT_EQ(submission->scenario_rollouts.size(), 1u);
    absl::StatusOr<SimAgentsRollouts> rollouts =
        RolloutsFromSubmission(submission->scenario_rollouts.front(), log_);
    ASSERT_TRUE(rollouts.ok()) << rollouts.status();
    rollouts_ = *std::move(rollouts);
  }

  SimAgentsLog log_;
  SimAgentsRollouts rollouts_;
};

void ExpectLikelihoodsInUnitInterval(const SceneRealism& realism) {
  for (const float likelihood :
       {realism.linear_speed_likelihood, realism.linear_acceleration_likelihood,
        realism.angular_speed_likelihood, realism.angular_acceleration_likelihood,
        realism.distance_to_nearest_object_likelihood, realism.collision_indication_likelihood,
        realism.time_to_collision_likelihood, realism.distance_to_road_edge_likelihood,
        realism.offroad_indication_likelihood, realism.traffic_light_violation_likelihood}) {
    EXPECT_GE(likelihood, 0.0f);
    EXPECT_LE(likelihood, 1.0f);
  }
  EXPECT_GT(realism.metametric, 0.0f);
  EXPECT_LT(realism.metametric, 1.0f);
}

// waymo.md 6: 50 simulated objects (the tracks valid at step 10); evaluated: the SDC and the
// 3 tracks to predict (the upstream metrics test: "4 objects to evaluate").
TEST_F(RealSubmissionTest, LogHasTheSimulatedAndEvaluatedObjects) {
  EXPECT_EQ(log_.scenario_id, "637f20cafde22ff8");
  EXPECT_EQ(log_.num_objects(), 50);
  int evaluated = 0;
  for (const SimAgentsObject& object : log_.objects) evaluated += object.evaluated ? 1 : 0;
  EXPECT_EQ(evaluated, 4);
  EXPECT_EQ(rollouts_.num_rollouts, 32);
}

TEST_F(RealSubmissionTest, SubmissionScoresAreLikelihoods) {
  for (const char* name : {"2024", "2025"}) {
    SCOPED_TRACE(name);
    const absl::StatusOr<SceneRealism> realism =
        ScoreSceneRealism(log_, rollouts_, *RealismConfigByName(name));
    ASSERT_TRUE(realism.ok()) << realism.status();
    ExpectLikelihoodsInUnitInterval(*realism);
    EXPECT_GT(realism->average_displacement_error, 0.0f);
    EXPECT_LE(realism->min_average_displacement_error, realism->average_displacement_error);
  }
}

// Quirk 8 (reference/waymo.md section 8): replaying the log scores about 0.80 on this scene with
// the 2024 config, not 1 (steps pooled, invalid steps at their stored values). A loose band.
TEST_F(RealSubmissionTest, LogReplayBeatsTheSubmissionKinematically) {
  const RealismConfig config = *RealismConfigByName("2024");
  const absl::StatusOr<SceneRealism> submitted = ScoreSceneRealism(log_, rollouts_, config);
  ASSERT_TRUE(submitted.ok()) << submitted.status();
  const absl::StatusOr<SceneRealism> replay = ScoreSceneRealism(log_, LogReplay(log_, 32), config);
  ASSERT_TRUE(replay.ok()) << replay.status();
  ExpectLikelihoodsInUnitInterval(*replay);
  RecordProperty("replay_metametric_2024", std::to_string(replay->metametric));
  RecordProperty("submission_metametric_2024", std::to_string(submitted->metametric));
  RecordProperty("replay_kinematic_2024", std::to_string(replay->kinematic_metrics));
  RecordProperty("submission_kinematic_2024", std::to_string(submitted->kinematic_metrics));
  EXPECT_GT(replay->kinematic_metrics, submitted->kinematic_metrics);
  EXPECT_GE(replay->metametric, 0.7f);
  EXPECT_LE(replay->metametric, 0.9f);
  EXPECT_NEAR(replay->min_average_displacement_error, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace trajbench::metrics
