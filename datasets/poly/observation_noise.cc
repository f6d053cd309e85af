#include "datasets/poly/observation_noise.h"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <array>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::poly {
namespace {

// One row of the thesis table: sigma_psi [rad], sigma_c [m], sigma_r [m] at 10 / 20 / 40 m.
struct TableRow {
  double sigma_psi;
  double sigma_c;
  std::array<double, 3> sigma_r;
};

TableRow NonEgoRow(scene::DatasetId dataset, scene::AgentType type) {
  const bool a2 = dataset == scene::DatasetId::kArgoverse2;
  switch (type) {
    case scene::AgentType::kCyclist:
      return a2 ? TableRow{2e-4, 0.027, {0.014, 0.022, 0.039}}
                : TableRow{3e-4, 0.027, {0.010, 0.015, 0.026}};
    case scene::AgentType::kPedestrian:
      return a2 ? TableRow{3e-4, 0.018, {0.007, 0.010, 0.017}}
                : TableRow{2e-5, 0.015, {4e-4, 6e-4, 0.001}};
    default:
      return a2 ? TableRow{6e-4, 0.044, {0.055, 0.062, 0.085}}
                : TableRow{3e-4, 0.017, {0.019, 0.027, 0.042}};
  }
}

}  // namespace

Eigen::Matrix2d EgoPositionCovariance(const EgoNoise& noise) {
  const double variance = noise.sigma_diag * noise.sigma_diag;
  Eigen::Matrix2d covariance;
  covariance << variance, noise.sigma_cov, noise.sigma_cov, variance;
  return covariance;
}

Eigen::Matrix2d NonEgoPositionCovariance(const PolarNoise& noise, const Eigen::Vector2d& agent,
                                         const Eigen::Vector2d& ego, double ego_heading) {
  const Eigen::Matrix2d to_global = Eigen::Rotation2Dd(ego_heading).toRotationMatrix();
  const Eigen::Vector2d local = to_global.transpose() * (agent - ego);
  const double range = local.norm();
  const double psi = std::atan2(local.y(), local.x());
  const double c = std::cos(psi);
  const double s = std::sin(psi);
  const double radial = noise.RadialVariance(range);
  const double tangential = noise.sigma_psi * noise.sigma_psi * range * range;
  Eigen::Matrix2d in_ego;
  in_ego << radial * c * c + tangential * s * s, (radial - tangential) * s * c,
      (radial - tangential) * s * c, radial * s * s + tangential * c * c;
  in_ego.diagonal().array() += noise.sigma_c * noise.sigma_c;
  return to_global * in_ego * to_global.transpose();
}

absl::StatusOr<PolarNoise> PolarNoiseFromRangeSigmas(double sigma_psi, double sigma_c,
                                                     const Eigen::Vector3d& ranges,
                                                     const Eigen::Vector3d& sigma_r) {
  if ((ranges.array() <= 0).any() || !ranges.allFinite() || !sigma_r.allFinite()) {
    return absl::InvalidArgumentError("ranges must be positive and finite");
  }
  if (ranges(0) == ranges(1) || ranges(1) == ranges(2) || ranges(0) == ranges(2)) {
    return absl::InvalidArgumentError("ranges must be distinct");
  }
  Eigen::Matrix3d design;
  for (int i = 0; i < 3; ++i) design.row(i) << 1.0, ranges(i), ranges(i) * ranges(i);
  const Eigen::Vector3d variances = sigma_r.array().square();
  // Non-negative least squares by enumerating the active sets of the three coefficients: the
  // problem is tiny and the exhaustive search is exact.
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double best_cost = variances.squaredNorm();
  for (int mask = 1; mask < 8; ++mask) {
    Eigen::Matrix3d active = Eigen::Matrix3d::Zero();
    int columns = 0;
    std::array<int, 3> index{};
    for (int j = 0; j < 3; ++j) {
      if (mask & (1 << j)) {
        active.col(columns) = design.col(j);
        index[columns++] = j;
      }
    }
    const Eigen::MatrixXd a = active.leftCols(columns);
    const Eigen::VectorXd solution = a.colPivHouseholderQr().solve(variances);
    if ((solution.array() < 0).any()) continue;
    const double cost = (a * solution - variances).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best.setZero();
      for (int k = 0; k < columns; ++k) best(index[k]) = solution(k);
    }
  }
  return PolarNoise{sigma_psi, best(0), best(1), best(2), sigma_c};
}

EgoNoise ThesisEgoNoise(scene::DatasetId dataset) {
  return dataset == scene::DatasetId::kArgoverse2 ? EgoNoise{0.012, 3e-6} : EgoNoise{0.008, -1e-7};
}

PolarNoise ThesisNonEgoNoise(scene::DatasetId dataset, scene::AgentType type) {
  const TableRow row = NonEgoRow(dataset, type);
  // The table's ranges are fixed and distinct, so this cannot fail.
  return *PolarNoiseFromRangeSigmas(
      row.sigma_psi, row.sigma_c, Eigen::Vector3d(10, 20, 40),
      Eigen::Vector3d(row.sigma_r[0], row.sigma_r[1], row.sigma_r[2]));
}

}  // namespace trajbench::poly
