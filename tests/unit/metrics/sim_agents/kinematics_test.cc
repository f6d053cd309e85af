#include "server/metrics/sim_agents/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trajbench::metrics {
namespace {

using Flags = std::vector<uint8_t>;

// reference/waymo.md section 6 item 1 (dt = 1): x = [5, 6, 8, 9, 9], heading = [0, 1, 3, 2, 0].
// Speed: (8-5)/2, (9-6)/2, (9-8)/2 = 1.5, 1.5, 0.5; accel at 2: (0.5-1.5)/2 = -0.5. Heading
// central differences 1.5, 0.5, -1.5 (doubled 3, 1, -3 lie inside (-pi, pi), so no wrap); angular
// accel at 2: (-1.5-1.5)/2 = -1.5.
TEST(KinematicsTest, UpstreamVectorsWithUnitTimeStep) {
  const std::vector<float> x = {5, 6, 8, 9, 9}, zeros(5, 0.0f), heading = {0, 1, 3, 2, 0};
  KinematicFeatures features;
  ComputeKinematicFeatures(x, zeros, zeros, heading, 1.0f, &features);
  EXPECT_TRUE(std::isnan(features.linear_speed[0]));
  EXPECT_FLOAT_EQ(features.linear_speed[1], 1.5f);
  EXPECT_FLOAT_EQ(features.linear_speed[2], 1.5f);
  EXPECT_FLOAT_EQ(features.linear_speed[3], 0.5f);
  EXPECT_TRUE(std::isnan(features.linear_speed[4]));
  EXPECT_FLOAT_EQ(features.linear_acceleration[2], -0.5f);
  EXPECT_TRUE(std::isnan(features.linear_acceleration[1]));
  EXPECT_TRUE(std::isnan(features.angular_speed[0]));
  EXPECT_FLOAT_EQ(features.angular_speed[1], 1.5f);
  EXPECT_FLOAT_EQ(features.angular_speed[2], 0.5f);
  EXPECT_FLOAT_EQ(features.angular_speed[3], -1.5f);
  EXPECT_TRUE(std::isnan(features.angular_speed[4]));
  EXPECT_FLOAT_EQ(features.angular_acceleration[2], -1.5f);
}

// Headings 3.0 -> -3.0 -> ... cross the +-pi seam: the step change is 2 pi - 6 = 0.2832 rad per
// step, not -6 rad. With dt = 0.5 the speed is 0.2832 / 0.5.
TEST(KinematicsTest, AngularSpeedWrapsAcrossThePiSeam) {
  const std::vector<float> heading = {3.0f, 3.0f + 0.2831853f - 2.0f * 3.14159265f,
                                      3.0f + 2.0f * 0.2831853f - 2.0f * 3.14159265f};
  const std::vector<float> zeros(3, 0.0f);
  KinematicFeatures features;
  ComputeKinematicFeatures(zeros, zeros, zeros, heading, 0.5f, &features);
  EXPECT_NEAR(features.angular_speed[1], 0.2831853f / 0.5f, 1e-5);
}

TEST(KinematicsTest, WrapAngleMapsIntoMinusPiToPi) {
  EXPECT_NEAR(WrapAngle(3.0f), 3.0f, 1e-6);
  EXPECT_NEAR(WrapAngle(4.0f), 4.0f - 2.0f * 3.14159265f, 1e-6);
  EXPECT_NEAR(WrapAngle(-4.0f), -4.0f + 2.0f * 3.14159265f, 1e-6);
  EXPECT_NEAR(WrapAngle(7.0f), 7.0f - 2.0f * 3.14159265f, 1e-6);
}

// Upstream: central_diff([0, .5, 1.5, 2, 3.5], pad 7) = [7, .75, .75, 1, 7].
TEST(KinematicsTest, CentralDifferencePadsBothEnds) {
  const std::vector<float> values = {0.0f, 0.5f, 1.5f, 2.0f, 3.5f};
  std::vector<float> out;
  CentralDifference(values, 7.0f, &out);
  const std::vector<float> expected = {7.0f, 0.75f, 0.75f, 1.0f, 7.0f};
  EXPECT_EQ(out, expected);
}

// Upstream validity rows TTTTT / FTTFF / FTFTF / TFTFT -> speed FTTTF / FFFFF / FFTFF / FTFTF,
// accel FFTFF / FFFFF / FFFFF / FFTFF.
TEST(KinematicsTest, UpstreamValidityRows) {
  const std::vector<Flags> rows = {
      {1, 1, 1, 1, 1}, {0, 1, 1, 0, 0}, {0, 1, 0, 1, 0}, {1, 0, 1, 0, 1}};
  const std::vector<Flags> speed = {
      {0, 1, 1, 1, 0}, {0, 0, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 1, 0, 1, 0}};
  const std::vector<Flags> accel = {
      {0, 0, 1, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 0, 0, 0}, {0, 0, 1, 0, 0}};
  for (size_t i = 0; i < rows.size(); ++i) {
    Flags speed_valid, acceleration_valid;
    ComputeKinematicValidity(rows[i], &speed_valid, &acceleration_valid);
    EXPECT_EQ(speed_valid, speed[i]) << "row " << i;
    EXPECT_EQ(acceleration_valid, accel[i]) << "row " << i;
  }
}

// Fewer than three steps: nothing is computable.
TEST(KinematicsTest, ShortSequencesAreAllPadding) {
  std::vector<float> out;
  CentralDifference(std::vector<float>{1.0f, 2.0f}, -1.0f, &out);
  EXPECT_EQ(out, (std::vector<float>{-1.0f, -1.0f}));
  Flags speed_valid, acceleration_valid;
  ComputeKinematicValidity(Flags{1, 1}, &speed_valid, &acceleration_valid);
  EXPECT_EQ(speed_valid, (Flags{0, 0}));
}

}  // namespace
}  // namespace trajbench::metrics
