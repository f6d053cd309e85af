#include "datasets/poly/observation_noise.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "datasets/poly/tracking_noise.h"

namespace trajbench::poly {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ObservationNoiseTest, EgoCovarianceLayout) {
  const Eigen::Matrix2d c = EgoPositionCovariance({0.1, 0.002});
  EXPECT_DOUBLE_EQ(c(0, 0), 0.01);
  EXPECT_DOUBLE_EQ(c(1, 1), 0.01);
  EXPECT_DOUBLE_EQ(c(0, 1), 0.002);
  EXPECT_DOUBLE_EQ(c(1, 0), 0.002);
}

TEST(ObservationNoiseTest, PolarModelAheadAndBeside) {
  // sigma_r^2(20) = 0.01 + 0.001 * 20 + 0.0001 * 400 = 0.07; tangential (0.01 * 20)^2 = 0.04;
  // sigma_c^2 = 0.0025.
  const PolarNoise noise{0.01, 0.01, 0.001, 0.0001, 0.05};
  const Eigen::Vector2d ego(100, 50);
  // Straight ahead of an ego facing +x: radial along x.
  Eigen::Matrix2d ahead = NonEgoPositionCovariance(noise, ego + Eigen::Vector2d(20, 0), ego, 0.0);
  EXPECT_NEAR(ahead(0, 0), 0.0725, 1e-12);
  EXPECT_NEAR(ahead(1, 1), 0.0425, 1e-12);
  EXPECT_NEAR(ahead(0, 1), 0.0, 1e-12);
  // The same relative geometry with the ego facing +y: the agent is 20 m ahead along +y, so the
  // radial variance is now along global y.
  Eigen::Matrix2d turned =
      NonEgoPositionCovariance(noise, ego + Eigen::Vector2d(0, 20), ego, kPi / 2);
  EXPECT_NEAR(turned(0, 0), 0.0425, 1e-12);
  EXPECT_NEAR(turned(1, 1), 0.0725, 1e-12);
  // Beside the ego (bearing 90 degrees, ego facing +x): radial along y.
  Eigen::Matrix2d beside = NonEgoPositionCovariance(noise, ego + Eigen::Vector2d(0, 20), ego, 0.0);
  EXPECT_NEAR(beside(0, 0), 0.0425, 1e-12);
  EXPECT_NEAR(beside(1, 1), 0.0725, 1e-12);
  // At 45 degrees: the off-diagonal is (sigma_r^2 - sigma_psi^2 r^2) / 2 = 0.015.
  const Eigen::Vector2d diagonal = ego + 20 / std::sqrt(2.0) * Eigen::Vector2d(1, 1);
  Eigen::Matrix2d oblique = NonEgoPositionCovariance(noise, diagonal, ego, 0.0);
  EXPECT_NEAR(oblique(0, 1), 0.015, 1e-12);
  EXPECT_NEAR(oblique(0, 0), 0.055 + 0.0025, 1e-12);
}

TEST(ObservationNoiseTest, RangeSigmasRecoverExactCoefficients) {
  // sigma_r^2 = 1e-3 + 1e-4 r + 1e-5 r^2 at 10, 20, 40 m.
  Eigen::Vector3d ranges(10, 20, 40);
  Eigen::Vector3d sigma;
  for (int i = 0; i < 3; ++i)
    sigma(i) = std::sqrt(1e-3 + 1e-4 * ranges(i) + 1e-5 * ranges(i) * ranges(i));
  absl::StatusOr<PolarNoise> noise = PolarNoiseFromRangeSigmas(1e-3, 0.1, ranges, sigma);
  ASSERT_TRUE(noise.ok());
  EXPECT_NEAR(noise->b0, 1e-3, 1e-12);
  EXPECT_NEAR(noise->b1, 1e-4, 1e-12);
  EXPECT_NEAR(noise->b2, 1e-5, 1e-12);
  EXPECT_FALSE(PolarNoiseFromRangeSigmas(0, 0, Eigen::Vector3d(10, 10, 40), sigma).ok());
  EXPECT_FALSE(PolarNoiseFromRangeSigmas(0, 0, Eigen::Vector3d(-1, 10, 40), sigma).ok());
}

TEST(ObservationNoiseTest, ThesisTableIsReproducedWithNonNegativeCoefficients) {
  // The thesis table's sigma_r at 10 / 20 / 40 m, rounded to the printed digits: the coefficients
  // must be non-negative and reproduce each value to within its rounding (plus a hair).
  struct Row {
    scene::DatasetId dataset;
    scene::AgentType type;
    double sigma_r[3];
    double rounding;
  };
  const Row rows[] = {
      {scene::DatasetId::kArgoverse2, scene::AgentType::kVehicle, {0.055, 0.062, 0.085}, 5e-4},
      {scene::DatasetId::kWaymo, scene::AgentType::kVehicle, {0.019, 0.027, 0.042}, 5e-4},
      {scene::DatasetId::kArgoverse2, scene::AgentType::kCyclist, {0.014, 0.022, 0.039}, 5e-4},
      {scene::DatasetId::kWaymo, scene::AgentType::kCyclist, {0.010, 0.015, 0.026}, 5e-4},
      {scene::DatasetId::kArgoverse2, scene::AgentType::kPedestrian, {0.007, 0.010, 0.017}, 5e-4},
      {scene::DatasetId::kWaymo, scene::AgentType::kPedestrian, {4e-4, 6e-4, 0.001}, 5e-5},
  };
  const double ranges[] = {10, 20, 40};
  for (const Row& row : rows) {
    const PolarNoise noise = ThesisNonEgoNoise(row.dataset, row.type);
    EXPECT_GE(noise.b0, 0);
    EXPECT_GE(noise.b1, 0);
    EXPECT_GE(noise.b2, 0);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::sqrt(noise.RadialVariance(ranges[i])), row.sigma_r[i], row.rounding * 1.2)
          << scene::DatasetIdName(row.dataset) << " " << scene::AgentTypeName(row.type) << " r "
          << ranges[i];
    }
  }
  EXPECT_DOUBLE_EQ(
      ThesisNonEgoNoise(scene::DatasetId::kArgoverse2, scene::AgentType::kVehicle).sigma_c, 0.044);
  EXPECT_DOUBLE_EQ(ThesisEgoNoise(scene::DatasetId::kWaymo).sigma_diag, 0.008);
}

TEST(TrackingNoiseTest, VelocityNoiseRotatesWithHeadingAndFinalStepIsTighter) {
  TrackingNoiseModel model = TrackingNoiseModel::Isotropic(0.3, 1.0);
  model.velocity_sigma_longitudinal = 2.0;
  model.velocity_sigma_lateral = 0.5;
  const Eigen::Matrix4d along_x = model.Covariance({0, 0}, 0.0, {0, 0}, 0.0, false);
  EXPECT_NEAR(along_x(0, 0), 0.09, 1e-12);
  EXPECT_NEAR(along_x(2, 2), 4.0, 1e-12);
  EXPECT_NEAR(along_x(3, 3), 0.25, 1e-12);
  const Eigen::Matrix4d along_y = model.Covariance({0, 0}, kPi / 2, {0, 0}, 0.0, true);
  EXPECT_NEAR(along_y(2, 2), 0.25, 1e-12);
  EXPECT_NEAR(along_y(3, 3), 4.0, 1e-12);
  EXPECT_NEAR(along_y(0, 0), 0.01, 1e-12);  // 0.09 / 9
}

}  // namespace
}  // namespace trajbench::poly
