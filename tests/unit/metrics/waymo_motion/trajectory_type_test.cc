#include "server/metrics/waymo_motion/trajectory_type.h"

#include <gtest/gtest.h>

#include <numbers>
#include <optional>

namespace trajbench::metrics {
namespace {

using scene::RawState;
using scene::RawTrack;

constexpr double kPi = std::numbers::pi;

RawState State(double x, double y, double heading, double vx, double vy) {
  RawState state;
  state.valid = true;
  state.x = x;
  state.y = y;
  state.heading = heading;
  state.vx = vx;
  state.vy = vy;
  return state;
}

// Three states: the current one (step 0), an invalid middle one, and the end state.
RawTrack Track(const RawState& start, const RawState& end) {
  RawTrack track;
  track.states = {start, RawState{}, end};
  return track;
}

std::optional<TrajectoryType> Classify(const RawState& end) {
  return ClassifyTrajectory(Track(State(0, 0, 0, 10, 0), end), 0);
}

// Speeds max(1, 1) < 2 m/s and displacement 2 < 3 m.
TEST(ClassifyTrajectoryTest, Stationary) {
  EXPECT_EQ(ClassifyTrajectory(Track(State(0, 0, 0, 1, 0), State(2, 0, 0, 1, 0)), 0),
            TrajectoryType::kStationary);
}

// Same displacement, but the end speed 3 m/s is not below 2 m/s: heading change 0, lateral 0.
TEST(ClassifyTrajectoryTest, SlowButFastEndIsStraight) {
  EXPECT_EQ(ClassifyTrajectory(Track(State(0, 0, 0, 1, 0), State(2, 0, 0, 3, 0)), 0),
            TrajectoryType::kStraight);
}

// Slow (1 m/s) but displaced 4 m >= 3 m: not stationary.
TEST(ClassifyTrajectoryTest, SlowButFarIsStraight) {
  EXPECT_EQ(ClassifyTrajectory(Track(State(0, 0, 0, 1, 0), State(4, 0, 0, 1, 0)), 0),
            TrajectoryType::kStraight);
}

// Heading change 0.1 < pi/6, lateral 1 < 2.5 m.
TEST(ClassifyTrajectoryTest, Straight) {
  EXPECT_EQ(Classify(State(20, 1, 0.1, 10, 0)), TrajectoryType::kStraight);
}

// Heading change -0.2 (|.| < pi/6 = 0.524), lateral -3 (|.| >= 2.5, to the right).
TEST(ClassifyTrajectoryTest, StraightRight) {
  EXPECT_EQ(Classify(State(20, -3, -0.2, 10, 0)), TrajectoryType::kStraightRight);
}

TEST(ClassifyTrajectoryTest, StraightLeft) {
  EXPECT_EQ(Classify(State(20, 3, 0.2, 10, 0)), TrajectoryType::kStraightLeft);
}

// Heading change -pi/2, lateral -10 < 0, longitudinal 10 >= 0.
TEST(ClassifyTrajectoryTest, RightTurn) {
  EXPECT_EQ(Classify(State(10, -10, -kPi / 2, 0, -10)), TrajectoryType::kRightTurn);
}

// Heading change pi, lateral -6 < 0, longitudinal -2 < 0. Its bucket is the right turn.
TEST(ClassifyTrajectoryTest, RightUTurnIsBucketedWithRightTurn) {
  const std::optional<TrajectoryType> type = Classify(State(-2, -6, kPi, -10, 0));
  ASSERT_EQ(type, TrajectoryType::kRightUTurn);
  EXPECT_EQ(TrajectoryBucket(*type), TrajectoryType::kRightTurn);
}

// Heading change pi/2, lateral 10 >= 0, longitudinal 10 >= 0.
TEST(ClassifyTrajectoryTest, LeftTurn) {
  EXPECT_EQ(Classify(State(10, 10, kPi / 2, 0, 10)), TrajectoryType::kLeftTurn);
}

// Heading change pi, lateral 6 >= 0, longitudinal -2 < 0.
TEST(ClassifyTrajectoryTest, LeftUTurn) {
  const std::optional<TrajectoryType> type = Classify(State(-2, 6, kPi, -10, 0));
  ASSERT_EQ(type, TrajectoryType::kLeftUTurn);
  EXPECT_EQ(TrajectoryBucket(*type), TrajectoryType::kLeftUTurn);
}

// Start heading pi/2: the world displacement (-3, 20) is 20 m along the heading and 3 m to its
// left (left of +y is -x), so straight-left; unrotated it would read as lateral 20.
TEST(ClassifyTrajectoryTest, DisplacementIsRotatedIntoStartHeading) {
  EXPECT_EQ(
      ClassifyTrajectory(Track(State(0, 0, kPi / 2, 0, 10), State(-3, 20, kPi / 2, 0, 10)), 0),
      TrajectoryType::kStraightLeft);
}

// The end state is the last valid one: with the final state invalid, the middle one counts.
TEST(ClassifyTrajectoryTest, UsesLastValidState) {
  RawTrack track;
  track.states = {State(0, 0, 0, 10, 0), State(10, 10, kPi / 2, 0, 10), State(20, 0, 0, 10, 0)};
  track.states[2].valid = false;
  EXPECT_EQ(ClassifyTrajectory(track, 0), TrajectoryType::kLeftTurn);
}

TEST(ClassifyTrajectoryTest, UnclassifiableWithoutCurrentOrLaterState) {
  RawTrack no_current = Track(State(0, 0, 0, 1, 0), State(20, 0, 0, 10, 0));
  no_current.states[0].valid = false;
  EXPECT_EQ(ClassifyTrajectory(no_current, 0), std::nullopt);
  RawTrack no_future = Track(State(0, 0, 0, 1, 0), State(20, 0, 0, 10, 0));
  no_future.states[2].valid = false;
  EXPECT_EQ(ClassifyTrajectory(no_future, 0), std::nullopt);
  EXPECT_EQ(ClassifyTrajectory(no_future, 7), std::nullopt);
}

TEST(TrajectoryTypeNameTest, ReferenceNames) {
  EXPECT_EQ(TrajectoryTypeName(TrajectoryType::kStraightLeft), "STRAIGHT_LEFT");
  EXPECT_EQ(TrajectoryTypeName(TrajectoryType::kRightUTurn), "RIGHT_U_TURN");
}

}  // namespace
}  // namespace trajbench::metrics
