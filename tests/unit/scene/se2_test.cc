#include "datasets/scene/se2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace trajbench::scene {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-12;

void ExpectNear(const Eigen::Vector2d& actual, double x, double y) {
  EXPECT_NEAR(actual.x(), x, kTolerance);
  EXPECT_NEAR(actual.y(), y, kTolerance);
}

TEST(WrapAngleTest, MapsIntoHalfOpenInterval) {
  EXPECT_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(3.0 * kPi), kPi);
  EXPECT_NEAR(WrapAngle(1.5 * kPi), -0.5 * kPi, kTolerance);
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, kTolerance);
  EXPECT_NEAR(WrapAngle(7.0), 7.0 - 2.0 * kPi, kTolerance);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2.0 * kPi, kTolerance);
  EXPECT_DOUBLE_EQ(WrapAngle(0.25), 0.25);
}

TEST(WrapAngleTest, NonFiniteGivesNan) {
  EXPECT_TRUE(std::isnan(WrapAngle(std::nan(""))));
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::infinity())));
}

TEST(Se2Test, DefaultIsIdentity) {
  const Se2 identity;
  EXPECT_EQ(identity.angle(), 0.0);
  ExpectNear(identity.ApplyToPoint(Eigen::Vector2d(2.0, -3.0)), 2.0, -3.0);
}

TEST(Se2Test, FromPoseMapsLocalAxesToWorld) {
  // Local frame of an object at (1, 2) heading north: its +x is world +y, its +y is world -x.
  const Se2 local_to_world = Se2::FromPose(1.0, 2.0, kPi / 2);
  ExpectNear(local_to_world.ApplyToPoint(Eigen::Vector2d(0.0, 0.0)), 1.0, 2.0);
  ExpectNear(local_to_world.ApplyToPoint(Eigen::Vector2d(1.0, 0.0)), 1.0, 3.0);
  ExpectNear(local_to_world.ApplyToPoint(Eigen::Vector2d(0.0, 1.0)), 0.0, 2.0);
}

TEST(Se2Test, DirectionsIgnoreTheTranslation) {
  const Se2 local_to_world = Se2::FromPose(1.0, 2.0, kPi / 2);
  ExpectNear(local_to_world.ApplyToDirection(Eigen::Vector2d(1.0, 0.0)), 0.0, 1.0);
  ExpectNear(local_to_world.ApplyToDirection(Eigen::Vector2d(3.0, 4.0)), -4.0, 3.0);
}

TEST(Se2Test, HeadingsAddTheAngleAndWrap) {
  const Se2 rotation = Se2::FromPose(5.0, 5.0, kPi / 2);
  EXPECT_NEAR(rotation.ApplyToHeading(0.0), kPi / 2, kTolerance);
  EXPECT_NEAR(rotation.ApplyToHeading(kPi / 2), kPi, kTolerance);
  EXPECT_NEAR(rotation.ApplyToHeading(0.75 * kPi), -0.75 * kPi, kTolerance);
}

TEST(Se2Test, RotationMatrixOfQuarterTurn) {
  const Eigen::Matrix2d rotation = Se2(kPi / 2, Eigen::Vector2d::Zero()).Rotation();
  EXPECT_NEAR(rotation(0, 0), 0.0, kTolerance);
  EXPECT_NEAR(rotation(0, 1), -1.0, kTolerance);
  EXPECT_NEAR(rotation(1, 0), 1.0, kTolerance);
  EXPECT_NEAR(rotation(1, 1), 0.0, kTolerance);
}

TEST(Se2Test, InverseMapsWorldIntoTheLocalFrame) {
  const Se2 world_to_local = Se2::FromPose(1.0, 2.0, kPi / 2).Inverse();
  EXPECT_NEAR(world_to_local.angle(), -kPi / 2, kTolerance);
  // -R(-pi/2) (1, 2) = -(2, -1).
  ExpectNear(world_to_local.translation(), -2.0, 1.0);
  ExpectNear(world_to_local.ApplyToPoint(Eigen::Vector2d(1.0, 3.0)), 1.0, 0.0);
  ExpectNear(world_to_local.ApplyToPoint(Eigen::Vector2d(0.0, 2.0)), 0.0, 1.0);
}

TEST(Se2Test, ComposedWithInverseIsIdentity) {
  const Se2 pose = Se2::FromPose(3.7, -1.2, 2.5);
  for (const Se2& product : {pose * pose.Inverse(), pose.Inverse() * pose}) {
    EXPECT_NEAR(product.angle(), 0.0, kTolerance);
    ExpectNear(product.translation(), 0.0, 0.0);
    ExpectNear(product.ApplyToPoint(Eigen::Vector2d(-4.0, 9.0)), -4.0, 9.0);
  }
}

TEST(Se2Test, CompositionAppliesTheRightOperandFirst) {
  const Se2 rotate = Se2::FromPose(0.0, 0.0, kPi / 2);
  const Se2 shift = Se2::FromPose(1.0, 0.0, 0.0);
  // rotate(shift(0, 0)) = rotate(1, 0) = (0, 1); shift(rotate(0, 0)) = (1, 0).
  ExpectNear((rotate * shift).ApplyToPoint(Eigen::Vector2d::Zero()), 0.0, 1.0);
  ExpectNear((shift * rotate).ApplyToPoint(Eigen::Vector2d::Zero()), 1.0, 0.0);
  EXPECT_NEAR((rotate * shift).angle(), kPi / 2, kTolerance);
}

TEST(Se2Test, ComposedAngleIsWrapped) {
  const Se2 turn = Se2::FromPose(0.0, 0.0, 3.0);
  EXPECT_NEAR((turn * turn).angle(), 6.0 - 2.0 * kPi, kTolerance);
  EXPECT_NEAR(Se2(-kPi, Eigen::Vector2d::Zero()).angle(), kPi, kTolerance);
}

}  // namespace
}  // namespace trajbench::scene
