#include "datasets/synthetic/synthetic_noise.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "datasets/poly/observation_noise.h"
#include "datasets/synthetic/scene_generator.h"

namespace trajbench::synthetic {
namespace {

TEST(SyntheticNoiseTest, DefaultsAreTheThesisTableValues) {
  // Thesis table "Estimated observation noise": ego sigma_diag / sigma_cov, vehicle sigma_psi and
  // sigma_c.
  const SyntheticNoise a2 = DefaultNoise(Domain::kA2);
  EXPECT_DOUBLE_EQ(a2.ego.sigma_diag, 0.012);
  EXPECT_DOUBLE_EQ(a2.ego.sigma_cov, 3e-6);
  EXPECT_DOUBLE_EQ(a2.non_ego.sigma_psi, 6e-4);
  EXPECT_DOUBLE_EQ(a2.non_ego.sigma_c, 0.044);
  const SyntheticNoise wo = DefaultNoise(Domain::kWo);
  EXPECT_DOUBLE_EQ(wo.ego.sigma_diag, 0.008);
  EXPECT_DOUBLE_EQ(wo.ego.sigma_cov, -1e-7);
  EXPECT_DOUBLE_EQ(wo.non_ego.sigma_psi, 3e-4);
  EXPECT_DOUBLE_EQ(wo.non_ego.sigma_c, 0.017);
  // Radial sigma at 20 m: 0.062 m (A2) and 0.027 m (WO), within the fit of three ranges.
  EXPECT_NEAR(std::sqrt(a2.non_ego.RadialVariance(20)), 0.062, 0.004);
  EXPECT_NEAR(std::sqrt(wo.non_ego.RadialVariance(20)), 0.027, 0.002);
}

TEST(SyntheticNoiseTest, TypeScalesFollowTheThesisSigmaC) {
  EXPECT_DOUBLE_EQ(TypeNoiseScale(Domain::kA2, scene::AgentType::kVehicle), 1.0);
  EXPECT_DOUBLE_EQ(TypeNoiseScale(Domain::kA2, scene::AgentType::kBus), 1.0);
  EXPECT_NEAR(TypeNoiseScale(Domain::kA2, scene::AgentType::kPedestrian), 0.018 / 0.044, 1e-12);
  EXPECT_NEAR(TypeNoiseScale(Domain::kWo, scene::AgentType::kCyclist), 0.027 / 0.017, 1e-12);
  const poly::PolarNoise scaled = ScalePolarNoise({0.1, 1.0, 2.0, 3.0, 0.5}, 2.0);
  EXPECT_DOUBLE_EQ(scaled.sigma_psi, 0.2);
  EXPECT_DOUBLE_EQ(scaled.b0, 4.0);
  EXPECT_DOUBLE_EQ(scaled.b1, 8.0);
  EXPECT_DOUBLE_EQ(scaled.b2, 12.0);
  EXPECT_DOUBLE_EQ(scaled.sigma_c, 1.0);
}

TEST(SyntheticNoiseTest, GaussianDrawHasTheCovariance) {
  Eigen::Matrix2d covariance;
  covariance << 4.0, 1.2, 1.2, 1.0;
  Rng rng(3);
  Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d x = SampleGaussian2(covariance, rng);
    sum += x * x.transpose();
  }
  // Standard errors: sqrt(2 / n) * 4 = 0.018, sqrt((4 + 1.44) / n) = 0.0074.
  EXPECT_NEAR(sum(0, 0) / n, 4.0, 0.07);
  EXPECT_NEAR(sum(1, 1) / n, 1.0, 0.02);
  EXPECT_NEAR(sum(0, 1) / n, 1.2, 0.03);
  EXPECT_TRUE(SampleGaussian2(Eigen::Matrix2d::Zero(), rng).isZero());
}

// Observed minus true positions of generated scenes, against the configured noise model: the
// Mahalanobis distance of a 2-D Gaussian residual has mean 2 (chi-square, 2 dof), and the ego's
// sample covariance estimates [[sigma_diag^2, sigma_cov], [sigma_cov, sigma_diag^2]].
TEST(SyntheticNoiseTest, ObservedResidualsMatchTheConfiguredNoise) {
  SyntheticOptions options;
  options.domain = Domain::kA2;
  options.seed = 9;
  SyntheticNoise noise;
  noise.ego = {0.3, 0.02};
  noise.non_ego = {0.005, 0.01, 0.002, 0.0005, 0.2};
  options.noise = noise;
  double mahalanobis = 0.0;
  int non_ego = 0;
  double pedestrian_mahalanobis = 0.0;
  int pedestrians = 0;
  double radial_squared = 0.0;
  double radial_expected = 0.0;
  Eigen::Matrix2d ego_sum = Eigen::Matrix2d::Zero();
  int ego_count = 0;
  for (int i = 0; i < 30; ++i) {
    absl::StatusOr<SceneWithTruth> generated = GenerateSceneWithTruth(options, i);
    ASSERT_TRUE(generated.ok()) << generated.status();
    const scene::RawScene& scene = generated->scene;
    for (size_t t = 0; t < scene.tracks.size(); ++t) {
      const scene::RawTrack& track = scene.tracks[t];
      for (size_t k = 0; k < track.states.size(); ++k) {
        const scene::RawState& observed = track.states[k];
        const scene::RawState& truth = generated->truth[t][k];
        ASSERT_EQ(observed.valid, truth.valid);
        if (!observed.valid) continue;
        const Eigen::Vector2d residual(observed.x - truth.x, observed.y - truth.y);
        if (static_cast<int>(t) == scene.ego_track_index) {
          ego_sum += residual * residual.transpose();
          ++ego_count;
          continue;
        }
        const scene::RawState& ego = generated->ego_truth[k];
        const Eigen::Vector2d agent(truth.x, truth.y);
        const Eigen::Vector2d sensor(ego.x, ego.y);
        if (track.type == scene::AgentType::kVehicle) {
          const Eigen::Matrix2d c =
              poly::NonEgoPositionCovariance(noise.non_ego, agent, sensor, ego.heading);
          mahalanobis += residual.dot(c.inverse() * residual);
          ++non_ego;
          const Eigen::Vector2d ray = (agent - sensor).normalized();
          const double range = (agent - sensor).norm();
          const double radial = residual.dot(ray);
          radial_squared += radial * radial;
          radial_expected +=
              noise.non_ego.RadialVariance(range) + noise.non_ego.sigma_c * noise.non_ego.sigma_c;
        } else if (track.type == scene::AgentType::kPedestrian) {
          const Eigen::Matrix2d c = poly::NonEgoPositionCovariance(
              ScalePolarNoise(noise.non_ego, 0.018 / 0.044), agent, sensor, ego.heading);
          pedestrian_mahalanobis += residual.dot(c.inverse() * residual);
          ++pedestrians;
        }
      }
    }
  }
  ASSERT_GT(non_ego, 20000);
  ASSERT_GT(pedestrians, 2000);
  // Standard error of the mean of a chi-square(2) sample: 2 / sqrt(n) (< 0.014 and < 0.045).
  EXPECT_NEAR(mahalanobis / non_ego, 2.0, 0.06);
  EXPECT_NEAR(pedestrian_mahalanobis / pedestrians, 2.0, 0.15);
  EXPECT_NEAR(radial_squared / radial_expected, 1.0, 0.05);
  ASSERT_EQ(ego_count, 30 * 110);
  const Eigen::Matrix2d ego_covariance = ego_sum / ego_count;
  // Standard errors with n = 3300: 0.0022 on the variances, 0.0016 on the covariance.
  EXPECT_NEAR(ego_covariance(0, 0), 0.09, 0.01);
  EXPECT_NEAR(ego_covariance(1, 1), 0.09, 0.01);
  EXPECT_NEAR(ego_covariance(0, 1), 0.02, 0.007);
}

}  // namespace
}  // namespace trajbench::synthetic
