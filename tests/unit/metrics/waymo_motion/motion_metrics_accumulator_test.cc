#include "server/metrics/waymo_motion/motion_metrics_accumulator.h"

#include <gtest/gtest.h>

#include "server/metrics/waymo_motion/motion_scene_metrics.h"

namespace trajbench::metrics {
namespace {

// One object with per-step (3 s, 5 s, 8 s) ADE (FDE = 2 ADE), miss, overlap and AP samples;
// every step counts the object once as ground truth.
MotionObjectScore Object(int64_t id, scene::AgentType type, TrajectoryType trajectory_type,
                         std::vector<double> ade, std::vector<bool> miss, std::vector<bool> overlap,
                         std::vector<std::vector<ApSample>> samples) {
  MotionObjectScore object;
  object.object_id = id;
  object.agent_type = type;
  object.trajectory_type = trajectory_type;
  for (size_t s = 0; s < 3; ++s) {
    MotionStepScore step;
    step.min_ade = ade[s];
    step.min_fde = 2.0 * ade[s];
    step.miss = miss[s];
    step.overlap = overlap[s];
    step.ap_samples = samples[s];
    step.soft_ap_samples = samples[s];
    step.counts_as_ground_truth = true;
    object.steps.push_back(step);
  }
  return object;
}

// Scenario A: vehicle 1 (STRAIGHT) and pedestrian 2 (STATIONARY).
MotionScenarioScore ScenarioA() {
  return {"a",
          {Object(1, scene::AgentType::kVehicle, TrajectoryType::kStraight, {1, 2, 3},
                  {false, true, true}, {false, false, true},
                  {{{.9, false}, {.5, true}}, {{.9, false}}, {{.9, false}}}),
           Object(2, scene::AgentType::kPedestrian, TrajectoryType::kStationary, {.5, 1, 1.5},
                  {false, false, true}, {false, false, false},
                  {{{.7, true}}, {{.7, true}}, {{.7, false}}})}};
}

// Scenario B: vehicle 3 (LEFT_TURN) and an object of type "other" that is reported but not part
// of the means over types.
MotionScenarioScore ScenarioB() {
  return {"b",
          {Object(3, scene::AgentType::kVehicle, TrajectoryType::kLeftTurn, {3, 4, 5},
                  {false, true, true}, {false, false, false},
                  {{{.8, true}}, {{.8, false}}, {{.8, false}}}),
           Object(4, scene::AgentType::kOther, TrajectoryType::kStraight, {100, 100, 100},
                  {true, true, true}, {true, true, true},
                  {{{.6, false}}, {{.6, false}}, {{.6, false}}})}};
}

// Hand derivation (challenge steps 3s / 5s / 8s):
// minADE: vehicle (1+3)/2, (2+4)/2, (3+5)/2 = 2, 3, 4; pedestrian .5, 1, 1.5; per step the mean
//   over the two types 1.25, 2, 2.75; headline (1.25 + 2 + 2.75) / 3 = 2. minFDE = 2 minADE.
// miss rate: vehicle 0, 1, 1; pedestrian 0, 0, 1; per step 0, .5, 1; headline .5.
// overlap: only vehicle 1 at 8 s: vehicle .5 at 8 s, per step 0, 0, .25; headline 1/12.
// mAP at 3 s, vehicle: STRAIGHT bucket .9 F, .5 T with 1 ground truth -> AP 1/2; LEFT_TURN .8 T
//   -> 1; mean over buckets .75 (pooling both buckets would give 2/3). Pedestrian 1. -> .875.
//   5 s: vehicle 0 (no hit), pedestrian 1 -> .5. 8 s: 0 and 0 -> 0. Headline (.875+.5+0)/3.
void ExpectHandValues(const std::map<std::string, double>& values) {
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@3s.vehicle"), 2.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@8s.vehicle"), 4.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@5s.pedestrian"), 1.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@3s"), 1.25);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@8s"), 2.75);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE"), 2.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE.vehicle"), 3.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE.pedestrian"), 1.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minADE@3s.other"), 100.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.minFDE"), 4.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.miss_rate@5s"), 0.5);
  EXPECT_DOUBLE_EQ(values.at("waymo.miss_rate"), 0.5);
  EXPECT_DOUBLE_EQ(values.at("waymo.overlap_rate@8s.vehicle"), 0.5);
  EXPECT_DOUBLE_EQ(values.at("waymo.overlap_rate@8s"), 0.25);
  EXPECT_DOUBLE_EQ(values.at("waymo.overlap_rate"), 0.25 / 3);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP@3s.vehicle"), 0.75);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP@3s"), 0.875);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP@5s"), 0.5);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP@8s"), 0.0);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP"), (0.875 + 0.5) / 3);
  EXPECT_DOUBLE_EQ(values.at("waymo.mAP.vehicle"), 0.25);
  EXPECT_DOUBLE_EQ(values.at("waymo.soft_mAP"), (0.875 + 0.5) / 3);
  EXPECT_FALSE(values.contains("waymo.mAP@3s.cyclist"));
}

TEST(MotionMetricsAccumulatorTest, MeansOverObjectsThenTypesThenSteps) {
  absl::StatusOr<MotionMetricsAccumulator> accumulator =
      MotionMetricsAccumulator::Create(MotionMetricsConfig());
  ASSERT_TRUE(accumulator.ok()) << accumulator.status();
  ASSERT_TRUE(accumulator->Add(ScenarioA()).ok());
  ASSERT_TRUE(accumulator->Add(ScenarioB()).ok());
  EXPECT_EQ(accumulator->num_scenarios(), 2);
  ExpectHandValues(accumulator->Values());
}

TEST(MotionMetricsAccumulatorTest, MergeEqualsSingleAccumulation) {
  absl::StatusOr<MotionMetricsAccumulator> first =
      MotionMetricsAccumulator::Create(MotionMetricsConfig());
  absl::StatusOr<MotionMetricsAccumulator> second =
      MotionMetricsAccumulator::Create(MotionMetricsConfig());
  ASSERT_TRUE(first.ok() && second.ok());
  ASSERT_TRUE(first->Add(ScenarioA()).ok());
  ASSERT_TRUE(second->Add(ScenarioB()).ok());
  ASSERT_TRUE(first->Merge(*second).ok());
  EXPECT_EQ(first->num_scenarios(), 2);
  ExpectHandValues(first->Values());
}

TEST(MotionMetricsAccumulatorTest, EmptyHasNoValues) {
  absl::StatusOr<MotionMetricsAccumulator> accumulator =
      MotionMetricsAccumulator::Create(MotionMetricsConfig());
  ASSERT_TRUE(accumulator.ok());
  EXPECT_TRUE(accumulator->Values().empty());
}

TEST(MotionMetricsAccumulatorTest, RejectsMismatchedSteps) {
  absl::StatusOr<MotionMetricsAccumulator> accumulator =
      MotionMetricsAccumulator::Create(MotionMetricsConfig());
  ASSERT_TRUE(accumulator.ok());
  MotionScenarioScore score = ScenarioA();
  score.objects[1].steps.pop_back();
  const absl::Status status = accumulator->Add(score);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("scenario 'a' object 2"), std::string::npos) << status;

  MotionMetricsConfig one_step;
  one_step.measurement_steps = {{15, 3.0, 6.0, "8s"}};
  absl::StatusOr<MotionMetricsAccumulator> other = MotionMetricsAccumulator::Create(one_step);
  ASSERT_TRUE(other.ok());
  EXPECT_EQ(accumulator->Merge(*other).code(), absl::StatusCode::kInvalidArgument);
}

TEST(MotionMetricsAccumulatorTest, RejectsInvalidConfig) {
  MotionMetricsConfig config;
  config.measurement_steps = {{16, 3.0, 6.0, "8.5s"}};
  EXPECT_EQ(MotionMetricsAccumulator::Create(config).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// Scenario A per scene, pooled over its two objects: minADE@3s (1 + .5) / 2; miss@8s 2 of 2;
// overlap@8s 1 of 2. No mAP (a dataset-level value).
TEST(MotionSceneMetricsTest, PoolsObjectsOfTheScene) {
  const SceneMetrics metrics = MotionSceneMetrics(ScenarioA(), MotionMetricsConfig());
  EXPECT_EQ(metrics.scene_id, "a");
  EXPECT_DOUBLE_EQ(metrics.values.at("waymo.minADE@3s").sum, 1.5);
  EXPECT_DOUBLE_EQ(metrics.values.at("waymo.minADE@3s").weight, 2.0);
  EXPECT_DOUBLE_EQ(metrics.values.at("waymo.minFDE@5s").value(), 3.0);
  EXPECT_DOUBLE_EQ(metrics.values.at("waymo.miss_rate@8s").value(), 1.0);
  EXPECT_DOUBLE_EQ(metrics.values.at("waymo.overlap_rate@8s").value(), 0.5);
  EXPECT_FALSE(metrics.values.contains("waymo.mAP@3s"));
  EXPECT_EQ(metrics.values.size(), 12u);
}

}  // namespace
}  // namespace trajbench::metrics
