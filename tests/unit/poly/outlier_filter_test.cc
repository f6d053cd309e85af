#include "datasets/poly/outlier_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include "tests/unit/poly/rts_test_track.h"

namespace trajbench::poly {
namespace {

using scene::AgentType;
using ::testing::HasSubstr;

// count samples at 10 Hz of the motion position(t), velocity(t).
Track Sample(int count, const std::function<Eigen::Vector2d(double)>& position,
             const std::function<Eigen::Vector2d(double)>& velocity) {
  Track track;
  for (int i = 0; i < count; ++i) {
    const double t = 0.1 * i;
    track.timestamps.push_back(t);
    track.positions.push_back(position(t));
    track.velocities.push_back(velocity(t));
  }
  return track;
}

// Straight-line constant acceleration along x: x = v0 t + a t^2 / 2.
Track AlongX(int count, double v0, double a) {
  return Sample(
      count, [=](double t) { return Eigen::Vector2d(v0 * t + 0.5 * a * t * t, 0.0); },
      [=](double t) { return Eigen::Vector2d(v0 + a * t, 0.0); });
}

// A vehicle on a circle of radius 50 m at 10 m/s (yaw rate 0.2 rad/s): longitudinal acceleration
// 0, lateral 2 m/s^2, jerk 0.4 m/s^3 - smooth and plausible. 51 samples = 5 s.
Track SmoothCurve() {
  const double radius = 50.0;
  const double speed = 10.0;
  const double omega = speed / radius;
  return Sample(
      51,
      [=](double t) {
        return Eigen::Vector2d(radius * std::sin(omega * t), radius * (1 - std::cos(omega * t)));
      },
      [=](double t) {
        return Eigen::Vector2d(speed * std::cos(omega * t), speed * std::sin(omega * t));
      });
}

OutlierAgent Agent(AgentType type, bool is_ego = false) {
  return OutlierAgent{scene::DatasetId::kArgoverse2, type, is_ego};
}

OutlierVerdict ClassifyOk(const Track& track, const OutlierAgent& agent,
                          const OutlierFilterOptions& options = {}) {
  const absl::StatusOr<OutlierVerdict> verdict = ClassifySegment(track.view(), agent, options);
  EXPECT_TRUE(verdict.ok()) << verdict.status();
  return verdict.value_or(OutlierVerdict{});
}

TEST(OutlierReasonTest, NamesAreStable) {
  EXPECT_EQ(OutlierReasonName(OutlierReason::kNone), "none");
  EXPECT_EQ(OutlierReasonName(OutlierReason::kTiming), "timing");
  EXPECT_EQ(OutlierReasonName(OutlierReason::kStatic), "static");
  EXPECT_EQ(OutlierReasonName(OutlierReason::kRtsDeviation), "rts_deviation");
  EXPECT_EQ(OutlierReasonName(OutlierReason::kRtsAcceleration), "rts_acceleration");
}

TEST(OutlierFilterOptionsTest, DefaultsAreTheThesisThresholds) {
  const OutlierFilterOptions options;
  EXPECT_EQ(options.timing_tolerance, 0.5);
  EXPECT_EQ(options.nominal_sampling_period, 0.1);
  EXPECT_EQ(options.static_max_length, 0.5);
  EXPECT_EQ(options.max_position_deviation, 2.0);
  EXPECT_EQ(options.vehicle.min, -10.0);
  EXPECT_EQ(options.vehicle.max, 6.0);
  EXPECT_EQ(options.cyclist.min, -4.0);
  EXPECT_EQ(options.cyclist.max, 2.0);
  EXPECT_EQ(options.pedestrian.min, -3.0);
  EXPECT_EQ(options.pedestrian.max, 2.0);
}

TEST(AccelerationRangeTest, FollowsTheTypeRules) {
  const OutlierFilterOptions options;
  for (AgentType type : {AgentType::kVehicle, AgentType::kBus, AgentType::kMotorcyclist}) {
    const std::optional<AccelerationRange> range = LongitudinalAccelerationRange(type, options);
    ASSERT_TRUE(range.has_value());
    EXPECT_EQ(range->min, -10.0);
    EXPECT_EQ(range->max, 6.0);
  }
  const std::optional<AccelerationRange> cyclist =
      LongitudinalAccelerationRange(AgentType::kCyclist, options);
  ASSERT_TRUE(cyclist.has_value());
  EXPECT_EQ(cyclist->min, -4.0);
  EXPECT_EQ(cyclist->max, 2.0);
  const std::optional<AccelerationRange> pedestrian =
      LongitudinalAccelerationRange(AgentType::kPedestrian, options);
  ASSERT_TRUE(pedestrian.has_value());
  EXPECT_EQ(pedestrian->min, -3.0);
  EXPECT_EQ(pedestrian->max, 2.0);
  for (AgentType type : {AgentType::kOther, AgentType::kUnknown, AgentType::kStatic}) {
    EXPECT_FALSE(LongitudinalAccelerationRange(type, options).has_value());
  }
}

RtsState StateWith(const Eigen::Vector2d& velocity, const Eigen::Vector2d& acceleration) {
  RtsState state;
  state << 0, 0, velocity, acceleration;
  return state;
}

// By hand: v = (3, 4) has |v| = 5; a = (-3, -4) projects to (-9 - 16) / 5 = -5, a = (4, -3) is
// perpendicular (0); at v = (0.3, 0.4), |v| = 0.5 is just enough and a = (3, 4) gives 2.5 / 0.5.
TEST(LongitudinalAccelerationTest, ProjectsOnTheVelocityDirection) {
  EXPECT_EQ(LongitudinalAcceleration(StateWith({3, 4}, {-3, -4}), 0.5), -5.0);
  EXPECT_EQ(LongitudinalAcceleration(StateWith({3, 4}, {4, -3}), 0.5), 0.0);
  EXPECT_EQ(LongitudinalAcceleration(StateWith({0.3, 0.4}, {3, 4}), 0.5), 5.0);
}

TEST(LongitudinalAccelerationTest, IsUndefinedBelowTheMinimumSpeed) {
  EXPECT_FALSE(LongitudinalAcceleration(StateWith({0.3, 0.0}, {-8, 0}), 0.5).has_value());
  EXPECT_FALSE(LongitudinalAcceleration(StateWith({0.0, 0.0}, {1, 0}), 0.0).has_value());
}

// (0,0) -> (3,0) -> (3,4) is 3 + 4 = 7 m; skipping an invalid far-away middle sample leaves the
// single segment (0,0) -> (3,4) of 5 m.
TEST(SpatialLengthTest, SumsDistancesBetweenValidSamples) {
  const std::vector<Eigen::Vector2d> path = {{0, 0}, {3, 0}, {3, 4}};
  EXPECT_DOUBLE_EQ(SpatialLength(path, {}), 7.0);
  const std::vector<Eigen::Vector2d> with_glitch = {{0, 0}, {100, 100}, {3, 4}};
  const bool valid[3] = {true, false, true};
  EXPECT_DOUBLE_EQ(SpatialLength(with_glitch, valid), 5.0);
  EXPECT_EQ(SpatialLength(std::vector<Eigen::Vector2d>{{1, 1}}, {}), 0.0);
}

std::vector<double> Times(int count, double dt) {
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(dt * i);
  return times;
}

// 10 Hz, T' = 5 s: the nominal 51 samples from the start step, spanning 5.0 s.
TEST(TimingWindowTest, SelectsTheNominalSampleCount) {
  const std::vector<double> times = Times(91, 0.1);
  const absl::StatusOr<TimingWindow> window = SelectTimingWindow(times, 10, 5.0);
  ASSERT_TRUE(window.ok()) << window.status();
  EXPECT_EQ(window->begin, 10u);
  EXPECT_EQ(window->end, 61u);
  EXPECT_NEAR(window->duration, 5.0, 1e-12);
  EXPECT_FALSE(window->is_outlier);
}

// Window [T' - 0.5, T' + 0.5) with binary-exact numbers: nominal period 0.25 s and T' = 2 s give
// 9 samples; spaced 0.1875 s they span 8 * 0.1875 = 1.5 s (lower bound, included), spaced
// 0.3125 s they span 2.5 s (upper bound, excluded).
TEST(TimingWindowTest, LowerBoundIsInclusiveUpperBoundExclusive) {
  OutlierFilterOptions options;
  options.nominal_sampling_period = 0.25;
  const std::vector<double> fast = Times(12, 0.1875);
  const absl::StatusOr<TimingWindow> lower = SelectTimingWindow(fast, 0, 2.0, options);
  ASSERT_TRUE(lower.ok()) << lower.status();
  EXPECT_EQ(lower->end, 9u);
  EXPECT_EQ(lower->duration, 1.5);
  EXPECT_FALSE(lower->is_outlier);
  const std::vector<double> slow = Times(12, 0.3125);
  const absl::StatusOr<TimingWindow> upper = SelectTimingWindow(slow, 0, 2.0, options);
  ASSERT_TRUE(upper.ok()) << upper.status();
  EXPECT_EQ(upper->duration, 2.5);
  EXPECT_TRUE(upper->is_outlier);
}

// A1-like: "5 s" of 51 samples with a 20 s hole spans 25 s.
TEST(TimingWindowTest, DelayedSamplesAreATimingOutlier) {
  std::vector<double> times = Times(51, 0.1);
  for (std::size_t k = 30; k < times.size(); ++k) times[k] += 20.0;
  const absl::StatusOr<TimingWindow> window = SelectTimingWindow(times, 0, 5.0);
  ASSERT_TRUE(window.ok()) << window.status();
  EXPECT_NEAR(window->duration, 25.0, 1e-9);
  EXPECT_TRUE(window->is_outlier);
}

// Starting at step 60 of 91 leaves 31 samples = 3 s < 4.5 s; starting at step 44 leaves 47
// samples = 4.6 s, which the window still accepts.
TEST(TimingWindowTest, TrackEndingEarlyShortensTheWindow) {
  const std::vector<double> times = Times(91, 0.1);
  const absl::StatusOr<TimingWindow> late = SelectTimingWindow(times, 60, 5.0);
  ASSERT_TRUE(late.ok()) << late.status();
  EXPECT_EQ(late->end, 91u);
  EXPECT_NEAR(late->duration, 3.0, 1e-9);
  EXPECT_TRUE(late->is_outlier);
  const absl::StatusOr<TimingWindow> almost = SelectTimingWindow(times, 44, 5.0);
  ASSERT_TRUE(almost.ok()) << almost.status();
  EXPECT_NEAR(almost->duration, 4.6, 1e-9);
  EXPECT_FALSE(almost->is_outlier);
}

TEST(TimingWindowTest, RejectsBadArguments) {
  const std::vector<double> times = Times(10, 0.1);
  EXPECT_EQ(SelectTimingWindow(times, 10, 5.0).status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_EQ(SelectTimingWindow({}, 0, 5.0).status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_EQ(SelectTimingWindow(times, 0, 0.0).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SelectTimingWindow(times, 0, std::nan("")).status().code(),
            absl::StatusCode::kInvalidArgument);
  OutlierFilterOptions options;
  options.nominal_sampling_period = 0.0;
  EXPECT_EQ(SelectTimingWindow(times, 0, 1.0, options).status().code(),
            absl::StatusCode::kInvalidArgument);
  std::vector<double> repeated = times;
  repeated[4] = repeated[3];
  const absl::Status status = SelectTimingWindow(repeated, 0, 1.0).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("step 4"));
}

TEST(ClassifySegmentTest, SmoothCurveIsNotAnOutlier) {
  const OutlierVerdict verdict = ClassifyOk(SmoothCurve(), Agent(AgentType::kVehicle));
  EXPECT_EQ(verdict.reason, OutlierReason::kNone);
  const OutlierVerdict ego = ClassifyOk(SmoothCurve(), Agent(AgentType::kVehicle, true));
  EXPECT_EQ(ego.reason, OutlierReason::kNone);
}

// A 5 m sideways jump of the observed position at step 25 (velocity observations unchanged).
// Following it would take a 3 m excursion within 0.1 s, an acceleration ~ 2 * 3 / 0.1^2 =
// 600 m/s^2, whereas the white-jerk model (q = 1) lets the acceleration change by
// sqrt(q dt) ~ 0.3 m/s^2 per step; leaving the one observation unexplained costs only
// 5^2 / (2 * 0.01) = 1250 in the MAP objective. So the smoothed path stays near the true one: the
// deviation at step 25 is close to 5 m (> 2 m), at the neighbours well under 2 m. It is reported
// as rts_deviation, the deviation check coming first. The acceleration it induces is sideways,
// not longitudinal, so the acceleration check alone would not catch it (second half).
TEST(ClassifySegmentTest, InjectedJumpIsAnRtsDeviation) {
  Track track = SmoothCurve();
  const Eigen::Vector2d normal(-std::sin(0.2 * 2.5), std::cos(0.2 * 2.5));
  track.positions[25] += 5.0 * normal;
  const OutlierVerdict verdict = ClassifyOk(track, Agent(AgentType::kVehicle));
  EXPECT_EQ(verdict.reason, OutlierReason::kRtsDeviation);
  EXPECT_EQ(verdict.step, 25u);
  EXPECT_GT(verdict.value, 2.0);
  EXPECT_LE(verdict.value, 5.0);

  OutlierFilterOptions no_deviation_check;
  no_deviation_check.max_position_deviation = 1e9;
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kVehicle), no_deviation_check).reason,
            OutlierReason::kNone);
}

// 4 m/s^2 along the direction of travel for the whole 5 s (from 1 m/s). Noise-free, so the MAP
// bound of the smoother (see rts_smoother_test) keeps positions within 4 * sqrt(0.01 / 10) =
// 0.13 m: no deviation. The smoothed acceleration is the true 4 m/s^2 except for the pull of the
// zero acceleration prior near the start, which only lowers it: above the pedestrian's 2 m/s^2,
// inside the vehicle's [-10, 6].
TEST(ClassifySegmentTest, AccelerationOfFourIsImplausibleOnlyForAPedestrian) {
  const Track track = AlongX(51, 1.0, 4.0);
  const OutlierVerdict pedestrian = ClassifyOk(track, Agent(AgentType::kPedestrian));
  EXPECT_EQ(pedestrian.reason, OutlierReason::kRtsAcceleration);
  EXPECT_GT(pedestrian.value, 2.0);
  EXPECT_LE(pedestrian.value, 4.0 + 1e-6);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kVehicle)).reason, OutlierReason::kNone);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kCyclist)).reason, OutlierReason::kRtsAcceleration);
}

// Vehicle limits: braking at -12 m/s^2 (30 -> 6 m/s in 2 s) and an ego accelerating at 7 m/s^2
// are outside [-10, 6]; MAP bound on the deviation 12 * sqrt(0.01 / 10) = 0.38 m.
TEST(ClassifySegmentTest, VehicleLimitsAreMinusTenAndSix) {
  const OutlierVerdict braking = ClassifyOk(AlongX(21, 30.0, -12.0), Agent(AgentType::kVehicle));
  EXPECT_EQ(braking.reason, OutlierReason::kRtsAcceleration);
  EXPECT_LT(braking.value, -10.0);
  const OutlierVerdict ego = ClassifyOk(AlongX(21, 5.0, 7.0), Agent(AgentType::kVehicle, true));
  EXPECT_EQ(ego.reason, OutlierReason::kRtsAcceleration);
  EXPECT_GT(ego.value, 6.0);
  EXPECT_EQ(ClassifyOk(AlongX(21, 30.0, -8.0), Agent(AgentType::kVehicle)).reason,
            OutlierReason::kNone);
}

// No acceleration check for other / unknown: 20 m/s^2 passes (deviation bound 0.63 m).
TEST(ClassifySegmentTest, OtherTypesHaveNoAccelerationCheck) {
  const Track track = AlongX(51, 1.0, 20.0);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kOther)).reason, OutlierReason::kNone);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kUnknown)).reason, OutlierReason::kNone);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kBus)).reason, OutlierReason::kRtsAcceleration);
}

// 0.3 m in 5 s (0.06 m/s): 50 segments of 6 mm.
TEST(ClassifySegmentTest, ShortTrajectoryIsStatic) {
  const OutlierVerdict verdict = ClassifyOk(AlongX(51, 0.06, 0.0), Agent(AgentType::kPedestrian));
  EXPECT_EQ(verdict.reason, OutlierReason::kStatic);
  EXPECT_NEAR(verdict.value, 0.3, 1e-12);
  EXPECT_FALSE(verdict.step.has_value());
  // The bound is inclusive: 4 steps of 0.125 m (binary-exact) make exactly 0.5 m.
  Track boundary = AlongX(5, 1.25, 0.0);
  for (int k = 0; k < 5; ++k) boundary.positions[k] = Eigen::Vector2d(0.125 * k, 0.0);
  EXPECT_EQ(SpatialLength(boundary.positions, {}), 0.5);
  EXPECT_EQ(ClassifyOk(boundary, Agent(AgentType::kVehicle)).reason, OutlierReason::kStatic);
}

// Out and back, x = 0.2 (1 - cos(2 pi t / 5)): displacement 0 but length 0.4 + 0.4 = 0.8 m (the
// 1-D path is monotone on each half and step 25 is the turning point, so the chords add up
// exactly). Length, not displacement, decides: not static. Its speed stays below 0.25 m/s and
// |a| below 0.2 (2 pi / 5)^2 = 0.32 m/s^2, so nothing else fires either.
TEST(ClassifySegmentTest, OutAndBackIsNotStatic) {
  const double w = 2.0 * std::numbers::pi / 5.0;
  const Track track = Sample(
      51, [=](double t) { return Eigen::Vector2d(0.2 * (1 - std::cos(w * t)), 0.0); },
      [=](double t) { return Eigen::Vector2d(0.2 * w * std::sin(w * t), 0.0); });
  EXPECT_NEAR(SpatialLength(track.positions, {}), 0.8, 1e-12);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kPedestrian)).reason, OutlierReason::kNone);
}

TEST(ClassifySegmentTest, SegmentWithoutValidStepIsStatic) {
  Track track = AlongX(5, 10.0, 0.0);
  for (std::size_t k = 0; k < 5; ++k) track.MarkInvalid(k);
  const OutlierVerdict verdict = ClassifyOk(track, Agent(AgentType::kVehicle));
  EXPECT_EQ(verdict.reason, OutlierReason::kStatic);
  EXPECT_EQ(verdict.value, 0.0);
}

// Unobserved steps are skipped by the deviation check: a garbage position at an invalid step
// does not make the smooth curve an outlier.
TEST(ClassifySegmentTest, InvalidStepsAreNotJudged) {
  Track track = SmoothCurve();
  track.positions[25] = Eigen::Vector2d(1e6, -1e6);
  track.MarkInvalid(25);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kVehicle)).reason, OutlierReason::kNone);
}

// A pedestrian braking at -2.5 m/s^2 (inside [-3, 2]) from 6 m/s, observed for 2 s (down to
// 1 m/s), followed by 1 s of unobserved steps. Predicted through, the velocity reverses at
// t = 2.4 s and reaches -1.5 m/s, where the same acceleration projects to +2.5 m/s^2 > 2: the
// trailing predicted steps must not be judged.
TEST(ClassifySegmentTest, TrailingUnobservedStepsAreNotJudged) {
  Track track = AlongX(31, 6.0, -2.5);
  for (std::size_t k = 21; k < 31; ++k) track.MarkInvalid(k);
  EXPECT_EQ(ClassifyOk(track, Agent(AgentType::kPedestrian)).reason, OutlierReason::kNone);
}

TEST(ClassifySegmentTest, RejectsBadInputAndOptions) {
  Track track = SmoothCurve();
  track.velocities.pop_back();
  EXPECT_EQ(ClassifySegment(track.view(), Agent(AgentType::kVehicle)).status().code(),
            absl::StatusCode::kInvalidArgument);
  track = SmoothCurve();
  track.positions[7].x() = std::numeric_limits<double>::quiet_NaN();
  const absl::Status status = ClassifySegment(track.view(), Agent(AgentType::kVehicle)).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("step 7: non-finite position"));
  OutlierFilterOptions options;
  options.max_position_deviation = -1.0;
  EXPECT_EQ(
      ClassifySegment(SmoothCurve().view(), Agent(AgentType::kVehicle), options).status().code(),
      absl::StatusCode::kInvalidArgument);
  options = OutlierFilterOptions();
  options.pedestrian = {2.0, -3.0};
  EXPECT_EQ(
      ClassifySegment(SmoothCurve().view(), Agent(AgentType::kVehicle), options).status().code(),
      absl::StatusCode::kInvalidArgument);
}

// 9 s at 10 m/s along x, 91 samples.
Track NineSecondTrack() { return AlongX(91, 10.0, 0.0); }

TEST(ClassifyTrajectoryTest, TimingIsCheckedFirst) {
  Track track = NineSecondTrack();
  for (std::size_t k = 30; k < track.timestamps.size(); ++k) track.timestamps[k] += 1.0;
  const absl::StatusOr<OutlierVerdict> verdict =
      ClassifyTrajectory(track.view(), Agent(AgentType::kVehicle), 0, 5.0);
  ASSERT_TRUE(verdict.ok()) << verdict.status();
  EXPECT_EQ(verdict->reason, OutlierReason::kTiming);
  EXPECT_NEAR(verdict->value, 6.0, 1e-9);
}

// The window [20, 71) contains the jump at track step 35; the verdict names the track step.
TEST(ClassifyTrajectoryTest, ReportsStepsOfTheWholeTrack) {
  Track track = NineSecondTrack();
  track.positions[35].y() += 5.0;
  const absl::StatusOr<OutlierVerdict> verdict =
      ClassifyTrajectory(track.view(), Agent(AgentType::kVehicle), 20, 5.0);
  ASSERT_TRUE(verdict.ok()) << verdict.status();
  EXPECT_EQ(verdict->reason, OutlierReason::kRtsDeviation);
  EXPECT_EQ(verdict->step, 35u);
  // The same jump outside the window [40, 91) is not seen.
  const absl::StatusOr<OutlierVerdict> later =
      ClassifyTrajectory(track.view(), Agent(AgentType::kVehicle), 40, 5.0);
  ASSERT_TRUE(later.ok()) << later.status();
  EXPECT_EQ(later->reason, OutlierReason::kNone);
}

TEST(ClassifyTrajectoryTest, RejectsBadInput) {
  const Track track = NineSecondTrack();
  EXPECT_EQ(ClassifyTrajectory(track.view(), Agent(AgentType::kVehicle), 91, 5.0).status().code(),
            absl::StatusCode::kOutOfRange);
  Track broken = NineSecondTrack();
  broken.positions.pop_back();
  EXPECT_EQ(ClassifyTrajectory(broken.view(), Agent(AgentType::kVehicle), 0, 5.0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::poly
