#include "datasets/analysis/trajectory_sampler.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <numbers>
#include <random>

#include "datasets/poly/bernstein.h"

namespace trajbench::analysis {
namespace {

Eigen::Vector2d Draw(const Eigen::Matrix2d& covariance, std::normal_distribution<double>& normal,
                     std::mt19937_64& rng) {
  const Eigen::Matrix2d factor = covariance.llt().matrixL();
  return factor * Eigen::Vector2d(normal(rng), normal(rng));
}

}  // namespace

std::vector<AnalysisTrajectory> SampleTrajectories(const TrajectorySamplerOptions& options,
                                                   int count) {
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = options.degree;
  const Eigen::MatrixXd prior_factor = options.prior_covariance_axis_order.llt().matrixL();
  const double duration = options.dt * (options.steps - 1);
  std::vector<AnalysisTrajectory> trajectories;
  trajectories.reserve(count);
  for (int i = 0; i < count; ++i) {
    Eigen::VectorXd standard(2 * n);
    for (int k = 0; k < 2 * n; ++k) standard(k) = normal(rng);
    const Eigen::VectorXd omega = prior_factor * standard;
    const Eigen::Vector2d start(200.0 * uniform(rng) - 100.0, 200.0 * uniform(rng) - 100.0);
    const double bearing = 2.0 * std::numbers::pi * uniform(rng);
    const double range = options.min_range + (options.max_range - options.min_range) * uniform(rng);
    const double ego_heading = 2.0 * std::numbers::pi * uniform(rng);
    const double ego_speed = options.max_ego_speed * uniform(rng);
    const Eigen::Vector2d ego_start =
        start + range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    const Eigen::Vector2d ego_velocity =
        ego_speed * Eigen::Vector2d(std::cos(ego_heading), std::sin(ego_heading));
    AnalysisTrajectory trajectory;
    for (int t = 0; t < options.steps; ++t) {
      const double time = options.dt * t;
      const Eigen::VectorXd phi = poly::BernsteinBasis(n, time / duration);
      Eigen::Vector2d position = start;
      for (int k = 0; k < n; ++k) {
        position += phi(k + 1) * Eigen::Vector2d(omega(k), omega(n + k));
      }
      Eigen::Matrix2d covariance;
      if (options.kind == NoiseModelKind::kEgo) {
        covariance = poly::EgoPositionCovariance(options.ego);
      } else {
        const Eigen::Vector2d ego = ego_start + time * ego_velocity;
        covariance = poly::NonEgoPositionCovariance(options.polar, position, ego, ego_heading);
        trajectory.ego_positions.push_back(ego);
        trajectory.ego_headings.push_back(ego_heading);
      }
      trajectory.times.push_back(time);
      trajectory.positions.push_back(position + Draw(covariance, normal, rng));
    }
    trajectories.push_back(std::move(trajectory));
  }
  return trajectories;
}

}  // namespace trajbench::analysis
