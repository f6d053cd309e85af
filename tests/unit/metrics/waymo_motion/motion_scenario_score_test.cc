#include "server/metrics/waymo_motion/motion_scenario_score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "server/metrics/waymo_motion/motion_metrics_accumulator.h"
#include "tests/unit/metrics/waymo_motion/synthetic_motion_scene.h"

namespace trajbench::metrics {
namespace {

using ::testing::HasSubstr;
using testing::MakeScene;
using testing::MakeTrack;
using testing::SmallConfig;
using testing::StateSpec;
using testing::Trajectory;

constexpr double kHeading45 = 0.78539816;
constexpr double kHeading180 = 3.14159;

// The 5-step synthetic scene of the reference tests (motion_metrics_test.cc CreateTestScenario):
// vehicle 1 moves (2,2) -> (10,10) in steps of (2,2) at heading pi/4 with current velocity
// (20, 20); vehicle 2 moves (-1,0) -> (-5,0) in steps of -1 at heading 3.14159 with current
// velocity (-10, 0). Both are to be predicted.
scene::RawScene ReferenceScene() {
  std::vector<StateSpec> first, second;
  for (int t = 0; t < 5; ++t) {
    first.push_back(
        {2.0 + 2 * t, 2.0 + 2 * t, kHeading45, t == 0 ? 20.0 : 0.0, t == 0 ? 20.0 : 0.0});
    second.push_back({-1.0 - t, 0.0, kHeading180, t == 0 ? -10.0 : 0.0, 0.0});
  }
  return MakeScene({MakeTrack(1, scene::AgentType::kVehicle, first),
                    MakeTrack(2, scene::AgentType::kVehicle, second)},
                   {0, 1});
}

waymo::MotionScenarioPredictions ExactPredictions() {
  waymo::MotionScenarioPredictions predictions;
  predictions.scenario_id = "test";
  predictions.objects = {{1, {Trajectory(0.5f, {4, 6, 8, 10}, {4, 6, 8, 10})}},
                         {2, {Trajectory(0.5f, {-2, -3, -4, -5}, {0, 0, 0, 0})}}};
  return predictions;
}

std::map<std::string, double> Accumulate(const MotionScenarioScore& score,
                                         const MotionMetricsConfig& config) {
  absl::StatusOr<MotionMetricsAccumulator> accumulator = MotionMetricsAccumulator::Create(config);
  EXPECT_TRUE(accumulator.ok()) << accumulator.status();
  EXPECT_TRUE(accumulator->Add(score).ok());
  return accumulator->Values();
}

// waymo.md 6.6, the reference ComputeMinADE case in single-object form. Trajectory 0 is the best
// for both objects (as the first joint prediction is in the reference):
//   object 1: errors |(4,0)-(4,4)| .. = 4, 6, 8, 10 -> ADE 7, FDE 10;
//   object 2: errors |(0,2)-(-2,0)| .. = 2, 3, 4, 5 times sqrt(2) -> ADE 3.5 sqrt(2), FDE 5
//   sqrt(2); mean over the objects: minADE (7 + 3.5 sqrt 2) / 2 = 5.97487, minFDE (10 + 5 sqrt 2) /
//   2 = 8.53553 (the reference's joint values: the mean over objects of the same joint prediction).
TEST(ScoreMotionScenarioTest, ReferenceMinAdeCase) {
  waymo::MotionScenarioPredictions predictions;
  predictions.scenario_id = "test";
  predictions.objects = {{1,
                          {Trajectory(0.5f, {4, 6, 8, 10}, {0, 0, 0, 0}),
                           Trajectory(0.5f, {14, 16, 18, 20}, {0, 0, 0, 0})}},
                         {2,
                          {Trajectory(0.5f, {0, 0, 0, 0}, {2, 3, 4, 5}),
                           Trajectory(0.5f, {0, 0, 0, 0}, {22, 23, 24, 25})}}};
  const MotionMetricsConfig config = SmallConfig();
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(ReferenceScene(), predictions, config);
  ASSERT_TRUE(score.ok()) << score.status();
  ASSERT_EQ(score->objects.size(), 2u);
  EXPECT_EQ(score->objects[0].object_id, 1);
  EXPECT_NEAR(*score->objects[0].steps[0].min_ade, 7.0, 1e-9);
  EXPECT_NEAR(*score->objects[0].steps[0].min_fde, 10.0, 1e-9);
  EXPECT_NEAR(*score->objects[1].steps[0].min_ade, 3.5 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(*score->objects[1].steps[0].min_fde, 5.0 * std::sqrt(2.0), 1e-9);

  const std::map<std::string, double> values = Accumulate(*score, config);
  EXPECT_NEAR(values.at("waymo.minADE@0.4s.vehicle"), 5.97487, 1e-4);
  EXPECT_NEAR(values.at("waymo.minFDE@0.4s.vehicle"), 8.53553, 1e-4);
  EXPECT_NEAR(values.at("waymo.minADE"), 5.97487, 1e-4);
  EXPECT_NEAR(values.at("waymo.minFDE"), 8.53553, 1e-4);
}

// Reference ComputeMissRateNoMisses: exact predictions -> miss rate 0, mAP 1 (each object is one
// true positive of its bucket).
TEST(ScoreMotionScenarioTest, ExactPredictionsHitEverything) {
  const MotionMetricsConfig config = SmallConfig();
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(ReferenceScene(), ExactPredictions(), config);
  ASSERT_TRUE(score.ok()) << score.status();
  const std::map<std::string, double> values = Accumulate(*score, config);
  EXPECT_EQ(values.at("waymo.miss_rate"), 0.0);
  EXPECT_EQ(values.at("waymo.mAP"), 1.0);
  EXPECT_EQ(values.at("waymo.soft_mAP"), 1.0);
  EXPECT_EQ(values.at("waymo.minADE"), 0.0);
}

// Reference ComputeMissRateLateral_2 in single-object form: object 2 at y = 1.01 is 1.01 m to
// the side of heading 3.14159 (> 1 m): object 2 misses, object 1 hits -> miss rate 1/2.
TEST(ScoreMotionScenarioTest, LateralMiss) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[1].trajectories[0].y = {1.01f, 1.01f, 1.01f, 1.01f};
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(ReferenceScene(), predictions, SmallConfig());
  ASSERT_TRUE(score.ok()) << score.status();
  EXPECT_EQ(score->objects[0].steps[0].miss, false);
  EXPECT_EQ(score->objects[1].steps[0].miss, true);
  EXPECT_EQ(Accumulate(*score, SmallConfig()).at("waymo.miss_rate"), 0.5);
}

// Reference ComputeVelocityScalingLatitudinal: speed bounds 1 .. 3 m/s, scales 0.5 .. 1; object 2
// ends 0.75 m to the side. Current speed 10 -> scale 1 (hit); 0 -> 0.5 (threshold 0.5 m, miss);
// 1.9999 -> 0.749975 (threshold < 0.75 m, miss); 2.001 -> 0.75025 (hit).
TEST(ScoreMotionScenarioTest, SpeedScalingUsesCurrentSpeed) {
  MotionMetricsConfig config = SmallConfig();
  config.speed_lower_bound = 1.0;
  config.speed_upper_bound = 3.0;
  config.speed_scale_lower = 0.5;
  config.speed_scale_upper = 1.0;
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[1].trajectories[0].y = {0, 0, 0, 0.75f};
  const auto object_2_miss = [&](double current_vx) {
    scene::RawScene scene = ReferenceScene();
    scene.tracks[1].states[0].vx = current_vx;
    absl::StatusOr<MotionScenarioScore> score = ScoreMotionScenario(scene, predictions, config);
    EXPECT_TRUE(score.ok()) << score.status();
    return score->objects[1].steps[0].miss.value();
  };
  EXPECT_FALSE(object_2_miss(-10.0));
  EXPECT_TRUE(object_2_miss(0.0));
  EXPECT_TRUE(object_2_miss(1.9999));
  EXPECT_FALSE(object_2_miss(2.001));
}

// Only the first max_predictions (6) trajectories count: six predictions 5 m to the side of
// object 1 and a seventh exact one -> object 1 still misses.
TEST(ScoreMotionScenarioTest, ScoresOnlyFirstMaxPredictions) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  std::vector<waymo::MotionScoredTrajectory>& trajectories = predictions.objects[0].trajectories;
  trajectories.assign(6, Trajectory(0.1f, {4, 6, 8, 10}, {9, 11, 13, 15}));
  trajectories.push_back(Trajectory(0.9f, {4, 6, 8, 10}, {4, 6, 8, 10}));
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(ReferenceScene(), predictions, SmallConfig());
  ASSERT_TRUE(score.ok()) << score.status();
  EXPECT_EQ(score->objects[0].steps[0].miss, true);
  EXPECT_EQ(score->objects[0].steps[0].ap_samples.size(), 6u);
}

// Two vehicles driving straight along +x at 10 m/s (x = 0, 1, 2, 3, 4), vehicle 2 50 m to the
// left. Vehicle 1: confidence .9 exact (hit), .8 0.5 m to the side (a second hit). Vehicle 2: .85
// 5 m to the side (miss), .7 exact (hit). Both classify STRAIGHT (4 m at 10 m/s, no turn).
//   mAP samples: .9 T, .85 F, .8 F (duplicate hit), .7 T; 2 ground truths: precisions 1, 1/2,
//   1/3, 1/2 at recalls 1/2, 1/2, 1/2, 1 -> AP = 1/2 * 1 + 1/2 * 1/2 = 0.75.
//   soft mAP drops the duplicate: .9 T, .85 F, .7 T: precisions 1, 1/2, 2/3 -> 1/2 + 1/2 * 2/3
//   = 5/6.
TEST(ScoreMotionScenarioTest, SoftMapDropsDuplicateHits) {
  std::vector<StateSpec> first, second;
  for (int t = 0; t < 5; ++t) {
    first.push_back({1.0 * t, 0.0, 0.0, 10.0, 0.0});
    second.push_back({1.0 * t, 50.0, 0.0, 10.0, 0.0});
  }
  const scene::RawScene scene = MakeScene({MakeTrack(1, scene::AgentType::kVehicle, first),
                                           MakeTrack(2, scene::AgentType::kVehicle, second)},
                                          {0, 1});
  waymo::MotionScenarioPredictions predictions;
  predictions.scenario_id = "test";
  predictions.objects = {{1,
                          {Trajectory(0.9f, {1, 2, 3, 4}, {0, 0, 0, 0}),
                           Trajectory(0.8f, {1, 2, 3, 4}, {0.5f, 0.5f, 0.5f, 0.5f})}},
                         {2,
                          {Trajectory(0.85f, {1, 2, 3, 4}, {55, 55, 55, 55}),
                           Trajectory(0.7f, {1, 2, 3, 4}, {50, 50, 50, 50})}}};
  const MotionMetricsConfig config = SmallConfig();
  absl::StatusOr<MotionScenarioScore> score = ScoreMotionScenario(scene, predictions, config);
  ASSERT_TRUE(score.ok()) << score.status();
  EXPECT_EQ(score->objects[0].trajectory_type, TrajectoryType::kStraight);
  EXPECT_EQ(score->objects[0].steps[0].ap_samples.size(), 2u);
  EXPECT_EQ(score->objects[0].steps[0].soft_ap_samples.size(), 1u);
  const std::map<std::string, double> values = Accumulate(*score, config);
  EXPECT_NEAR(values.at("waymo.mAP@0.4s.vehicle"), 0.75, 1e-6);
  EXPECT_NEAR(values.at("waymo.soft_mAP@0.4s.vehicle"), 5.0 / 6.0, 1e-6);
  EXPECT_EQ(values.at("waymo.miss_rate"), 0.0);
}

// Vehicle 1 (4 m x 2 m) drives +x from the origin; vehicle 2 (4 m x 2 m) stands at (10, 0).
// Predicted points (2,0), (4,0), (6,0), (8,0), heading 0 from the points. Up to point 2 the
// predicted box reaches x = 8, where vehicle 2's box starts: touching, zero area, no overlap. At
// point 3 the boxes share [8, 10] x [-1, 1]: overlap.
class OverlapTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config_ = SmallConfig();
    config_.measurement_steps = {{2, 1.0, 2.0, "0.3s"}, {3, 1.0, 2.0, "0.4s"}};
    std::vector<StateSpec> mover, parked;
    for (int t = 0; t < 5; ++t) {
      mover.push_back({2.0 * t, 0.0, 0.0, 20.0, 0.0});
      parked.push_back({10.0, 0.0, 0.0, 0.0, 0.0});
    }
    scene_ = MakeScene({MakeTrack(1, scene::AgentType::kVehicle, mover, 4.0, 2.0),
                        MakeTrack(2, scene::AgentType::kVehicle, parked, 4.0, 2.0)},
                       {0});
    predictions_.scenario_id = "test";
    predictions_.objects = {{1, {Trajectory(0.6f, {2, 4, 6, 8}, {0, 0, 0, 0})}}};
  }

  std::vector<bool> Overlaps() {
    absl::StatusOr<MotionScenarioScore> score = ScoreMotionScenario(scene_, predictions_, config_);
    EXPECT_TRUE(score.ok()) << score.status();
    return {score->objects[0].steps[0].overlap, score->objects[0].steps[1].overlap};
  }

  MotionMetricsConfig config_;
  scene::RawScene scene_;
  waymo::MotionScenarioPredictions predictions_;
};

TEST_F(OverlapTest, TouchingIsNotOverlapping) {
  EXPECT_EQ(Overlaps(), (std::vector<bool>{false, true}));
}

// Only the most confident trajectory is tested: a .9 trajectory ending at (4, 0) (box up to
// x = 6) hides the overlapping .6 one.
TEST_F(OverlapTest, UsesMostConfidentTrajectory) {
  predictions_.objects[0].trajectories.push_back(Trajectory(0.9f, {1, 2, 3, 4}, {0, 0, 0, 0}));
  EXPECT_EQ(Overlaps(), (std::vector<bool>{false, false}));
}

// An object not valid at the current step is not an obstacle.
TEST_F(OverlapTest, IgnoresObjectsInvalidAtCurrentStep) {
  scene_.tracks[1].states[0].valid = false;
  EXPECT_EQ(Overlaps(), (std::vector<bool>{false, false}));
}

// Points (7.5,-5.5), (7.5,-4.5), (7.5,-3.5), (7.5,-2.5) give heading pi/2: the box at
// (7.5, -2.5) spans x in [6.5, 8.5], y in [-4.5, -0.5] and overlaps vehicle 2's [8, 12] x [-1, 1];
// at (7.5, -3.5) it ends at y = -1.5 (a gap). Had the box kept heading 0 it would span y in
// [-3.5, -1.5] at (7.5, -2.5): no overlap.
TEST_F(OverlapTest, PredictedBoxFollowsTrajectoryHeading) {
  predictions_.objects[0].trajectories[0] =
      Trajectory(0.6f, {7.5f, 7.5f, 7.5f, 7.5f}, {-5.5f, -4.5f, -3.5f, -2.5f});
  EXPECT_EQ(Overlaps(), (std::vector<bool>{false, true}));
}

// Ground truth invalid at the measurement point (track step 4): no FDE, no miss, no AP samples;
// the ADE uses the valid points 0..2 only (errors 1, 1, 1 for a prediction 1 m to the side).
TEST(ScoreMotionScenarioTest, InvalidFinalTruthLeavesFinalMetricsAbsent) {
  std::vector<StateSpec> states;
  for (int t = 0; t < 5; ++t) {
    states.push_back({1.0 * t, 0.0, 0.0, 10.0, 0.0, t != 4});
  }
  const scene::RawScene scene = MakeScene({MakeTrack(1, scene::AgentType::kVehicle, states)}, {0});
  waymo::MotionScenarioPredictions predictions;
  predictions.scenario_id = "test";
  predictions.objects = {{1, {Trajectory(1.0f, {1, 2, 3, 4}, {1, 1, 1, 1})}}};
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(scene, predictions, SmallConfig());
  ASSERT_TRUE(score.ok()) << score.status();
  const MotionStepScore& step = score->objects[0].steps[0];
  EXPECT_NEAR(step.min_ade.value(), 1.0, 1e-9);
  EXPECT_FALSE(step.min_fde.has_value());
  EXPECT_FALSE(step.miss.has_value());
  EXPECT_TRUE(step.ap_samples.empty());
  EXPECT_FALSE(step.counts_as_ground_truth);
}

void ExpectInvalid(const scene::RawScene& scene,
                   const waymo::MotionScenarioPredictions& predictions, const std::string& part) {
  absl::StatusOr<MotionScenarioScore> score =
      ScoreMotionScenario(scene, predictions, SmallConfig());
  ASSERT_FALSE(score.ok());
  EXPECT_EQ(score.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(score.status().message()), HasSubstr(part));
}

TEST(ScoreMotionScenarioErrorsTest, ObjectNotToPredict) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects.push_back({7, {Trajectory(0.5f, {0, 0, 0, 0}, {0, 0, 0, 0})}});
  ExpectInvalid(ReferenceScene(), predictions, "scenario 'test' object 7");
}

TEST(ScoreMotionScenarioErrorsTest, MissingObject) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects.pop_back();
  ExpectInvalid(ReferenceScene(), predictions, "object 2: in tracks_to_predict but not predicted");
}

TEST(ScoreMotionScenarioErrorsTest, ObjectPredictedTwice) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects.push_back(predictions.objects[0]);
  ExpectInvalid(ReferenceScene(), predictions, "object 1: predicted twice");
}

TEST(ScoreMotionScenarioErrorsTest, NanPoint) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[1].trajectories.push_back(
      Trajectory(0.1f, {0, 0, std::numeric_limits<float>::quiet_NaN(), 0}, {0, 0, 0, 0}));
  ExpectInvalid(ReferenceScene(), predictions, "object 2 trajectory 1 point 2");
}

TEST(ScoreMotionScenarioErrorsTest, NanConfidence) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[0].trajectories[0].confidence = std::numeric_limits<float>::quiet_NaN();
  ExpectInvalid(ReferenceScene(), predictions, "object 1 trajectory 0: confidence");
}

TEST(ScoreMotionScenarioErrorsTest, WrongPointCount) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[0].trajectories[0].x.push_back(12);
  ExpectInvalid(ReferenceScene(), predictions, "object 1 trajectory 0: 5 x and 4 y values");
}

TEST(ScoreMotionScenarioErrorsTest, NoTrajectory) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.objects[0].trajectories.clear();
  ExpectInvalid(ReferenceScene(), predictions, "object 1: no trajectory");
}

TEST(ScoreMotionScenarioErrorsTest, ScenarioMismatch) {
  waymo::MotionScenarioPredictions predictions = ExactPredictions();
  predictions.scenario_id = "other";
  ExpectInvalid(ReferenceScene(), predictions, "'other'");
}

TEST(ScoreMotionScenarioErrorsTest, CurrentStepMismatch) {
  scene::RawScene scene = ReferenceScene();
  scene.current_step = 1;
  ExpectInvalid(scene, ExactPredictions(), "current step 1");
}

}  // namespace
}  // namespace trajbench::metrics
