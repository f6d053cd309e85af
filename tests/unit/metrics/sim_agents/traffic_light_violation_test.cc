#include "server/metrics/sim_agents/traffic_light_violation.h"

#include <gtest/gtest.h>

#include <vector>

#include "server/metrics/sim_agents/trajectory_features.h"

namespace trajbench::metrics {
namespace {

using scene::TrafficSignalState;

Polyline3f Line(std::initializer_list<std::pair<float, float>> points) {
  Polyline3f polyline;
  for (const auto& [x, y] : points) polyline.emplace_back(x, y, 0.0f);
  return polyline;
}

// Two parallel eastbound lanes: id 1 along y = 0 and id 2 along y = 10, points every 5 m from
// x = 0 to 20. Lane 1 has a signal with its stop point at (10, 0) in the given state at every
// step. 6 steps.
SimAgentsLog TwoLaneLog(TrafficSignalState state) {
  SimAgentsLog log;
  log.current_step = 1;
  log.num_future_steps = 4;
  log.signal_lanes = {{1, Line({{0, 0}, {5, 0}, {10, 0}, {15, 0}, {20, 0}})},
                      {2, Line({{0, 10}, {5, 10}, {10, 10}, {15, 10}, {20, 10}})}};
  log.signal_states.assign(log.num_steps(),
                           {SignalState{1, state, Eigen::Vector3f(10.0f, 0.0f, 0.0f)}});
  return log;
}

// An object driving east at 1 m per step from x = 7.5 at lateral position y: it passes x = 10
// between steps 2 (x = 9.5) and 3 (x = 10.5).
std::vector<uint8_t> ViolationsAlong(const SimAgentsLog& log, float y) {
  std::vector<float> xs, ys;
  for (int s = 0; s < log.num_steps(); ++s) {
    xs.push_back(7.5f + static_cast<float>(s));
    ys.push_back(y);
  }
  const std::vector<uint8_t> valid(log.num_steps(), 1);
  std::vector<uint8_t> out(log.num_steps(), 0);
  TrafficLightViolationChecker(log, FeatureOptions{}).Violations(xs, ys, valid, 0, out);
  return out;
}

TEST(TrafficLightViolationTest, CrossingTheStopPointOnRedIsAViolation) {
  EXPECT_EQ(ViolationsAlong(TwoLaneLog(TrafficSignalState::kStop), 0.0f),
            (std::vector<uint8_t>{0, 0, 0, 1, 0, 0}));
  EXPECT_EQ(ViolationsAlong(TwoLaneLog(TrafficSignalState::kArrowStop), 0.0f),
            (std::vector<uint8_t>{0, 0, 0, 1, 0, 0}));
}

TEST(TrafficLightViolationTest, GreenOrFlashingRedIsNoViolation) {
  EXPECT_EQ(ViolationsAlong(TwoLaneLog(TrafficSignalState::kGo), 0.0f), std::vector<uint8_t>(6, 0));
  EXPECT_EQ(ViolationsAlong(TwoLaneLog(TrafficSignalState::kFlashingStop), 0.0f),
            std::vector<uint8_t>(6, 0));
}

// The same crossing in the other lane (y = 10, nearest lane 2 which has no signal) does not count,
// although its projection on lane 1's fence crosses the stop point.
TEST(TrafficLightViolationTest, CrossingWhileInAnotherLaneIsNoViolation) {
  EXPECT_EQ(ViolationsAlong(TwoLaneLog(TrafficSignalState::kStop), 10.0f),
            std::vector<uint8_t>(6, 0));
}

// Invalid at the crossing step: no violation; no signal states: the checker is inactive.
TEST(TrafficLightViolationTest, InvalidStepOrNoSignalsGiveNothing) {
  const SimAgentsLog log = TwoLaneLog(TrafficSignalState::kStop);
  std::vector<float> xs, ys(log.num_steps(), 0.0f);
  for (int s = 0; s < log.num_steps(); ++s) xs.push_back(7.5f + static_cast<float>(s));
  std::vector<uint8_t> valid(log.num_steps(), 1), out(log.num_steps(), 0);
  valid[3] = 0;
  TrafficLightViolationChecker(log, FeatureOptions{}).Violations(xs, ys, valid, 0, out);
  EXPECT_EQ(out, std::vector<uint8_t>(6, 0));
  SimAgentsLog no_signals = log;
  no_signals.signal_states.clear();
  EXPECT_FALSE(TrafficLightViolationChecker(no_signals, FeatureOptions{}).active());
}

// Quirk 6: lane A (0,0) -> (10,0) and lane B (10,3) -> (0,3). For (9, 1) the point-to-segment
// distances are 1 (A) and 2 (B); the reference's "+" distance is |(9,1) + 0.9 (10,0)| = 18.03 for
// A and |(-1,-2) + 0.1 (-10,0)| = sqrt(8) for B, so B is "nearest" by default.
TEST(TrafficLightViolationTest, PlusDistanceQuirkChoosesTheNearestLane) {
  SimAgentsLog log;
  log.current_step = 0;
  log.num_future_steps = 1;
  log.signal_lanes = {{1, Line({{0, 0}, {10, 0}})}, {2, Line({{10, 3}, {0, 3}})}};
  log.signal_states.assign(log.num_steps(), {SignalState{1, TrafficSignalState::kStop,
                                                         Eigen::Vector3f(5.0f, 0.0f, 0.0f)}});
  EXPECT_EQ(TrafficLightViolationChecker(log, FeatureOptions{}).NearestLane(9, 1), 1);
  FeatureOptions corrected;
  corrected.traffic_light_plus_distance = false;
  EXPECT_EQ(TrafficLightViolationChecker(log, corrected).NearestLane(9, 1), 0);
}

// Quirk 6, start-point mask: lanes are zero-padded to the longest one (A, 3 points) and a segment
// counts when its start point is real, so the shorter lane B (90,0) -> (100,0) also has a segment
// from (100,0) to the padding (0,0). For (101, 0) that segment's projection parameter is negative
// (clipped to 0), giving distance |(1, 0)| = 1; B's real segment gives |(11,0) + (10,0)| = 21 and
// A (101,5) -> (106,5) -> (111,5) gives |(0,-5)| = 5. So B by default, A with the corrected mask.
TEST(TrafficLightViolationTest, StartPointMaskQuirkAddsThePaddingSegment) {
  SimAgentsLog log;
  log.current_step = 0;
  log.num_future_steps = 1;
  log.signal_lanes = {{1, Line({{101, 5}, {106, 5}, {111, 5}})}, {2, Line({{90, 0}, {100, 0}})}};
  log.signal_states.assign(log.num_steps(),
                           {SignalState{1, TrafficSignalState::kStop, Eigen::Vector3f(106, 5, 0)}});
  EXPECT_EQ(TrafficLightViolationChecker(log, FeatureOptions{}).NearestLane(101, 0), 1);
  FeatureOptions corrected;
  corrected.traffic_light_start_point_mask = false;
  EXPECT_EQ(TrafficLightViolationChecker(log, corrected).NearestLane(101, 0), 0);
}

// Through ComputeLogFeatures: the evaluated object drives through the red light on lane 1 and is
// flagged at future step 1 (full step 3); the log has 6 steps, current step 1.
TEST(TrafficLightViolationTest, LogFeaturesReportTheViolation) {
  SimAgentsLog log = TwoLaneLog(TrafficSignalState::kStop);
  log.road_edges = {Line({{-50, -5}, {50, -5}})};
  SimAgentsObject car;
  car.evaluated = true;
  car.type = scene::AgentType::kVehicle;
  car.length = 4;
  car.width = 2;
  car.height = 1.5f;
  for (int s = 0; s < log.num_steps(); ++s) {
    car.x.push_back(7.5f + static_cast<float>(s));
    car.y.push_back(0);
    car.z.push_back(0);
    car.heading.push_back(0);
    car.valid.push_back(1);
  }
  log.objects = {car};
  const absl::StatusOr<TrajectoryFeatures> features = ComputeLogFeatures(log);
  ASSERT_TRUE(features.ok()) << features.status();
  EXPECT_EQ(features->traffic_light_violation, (std::vector<uint8_t>{0, 1, 0, 0}));
}

}  // namespace
}  // namespace trajbench::metrics
