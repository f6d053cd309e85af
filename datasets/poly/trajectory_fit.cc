#include "datasets/poly/trajectory_fit.h"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"

namespace trajbench::poly {
namespace {

absl::Status CheckSamples(const Eigen::Ref<const Eigen::VectorXd>& times,
                          const Positions& positions, int degree, double t0, double t1,
                          int free_points) {
  if (degree < 0 || degree > kMaxBernsteinDegree) {
    return absl::InvalidArgumentError(
        absl::StrCat("degree ", degree, " is outside 0..", kMaxBernsteinDegree));
  }
  if (times.size() != positions.rows()) {
    return absl::InvalidArgumentError(
        absl::StrCat(times.size(), " times but ", positions.rows(), " positions"));
  }
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("curve interval [", t0, ", ", t1, "] is empty or not finite"));
  }
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times(i)) || !positions.row(i).allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat("sample ", i, ": non-finite time or position"));
    }
  }
  if (times.size() < free_points) {
    return absl::InvalidArgumentError(absl::StrCat(times.size(), " samples cannot determine ",
                                                   free_points, " control points of degree ",
                                                   degree));
  }
  return absl::OkStatus();
}

}  // namespace

Eigen::VectorXd NormalizedTimes(const Eigen::Ref<const Eigen::VectorXd>& times, double t0,
                                double t1) {
  return (times.array() - t0) / (t1 - t0);
}

absl::StatusOr<BernsteinCurve> FitLeastSquares(const Eigen::Ref<const Eigen::VectorXd>& times,
                                               const Positions& positions, int degree, double t0,
                                               double t1, bool fix_first_point) {
  const int free_points = fix_first_point ? degree : degree + 1;
  if (absl::Status status = CheckSamples(times, positions, degree, t0, t1, free_points);
      !status.ok()) {
    return status;
  }
  const Eigen::MatrixXd basis = BernsteinBasisMatrix(degree, NormalizedTimes(times, t0, t1));
  ControlPoints control_points(degree + 1, 2);
  if (fix_first_point) {
    const Eigen::RowVector2d origin = positions.row(0);
    const Positions relative = positions.rowwise() - origin;
    const Eigen::MatrixXd free_basis = basis.rightCols(degree);
    control_points.row(0).setZero();
    if (degree > 0) {
      control_points.bottomRows(degree) = free_basis.colPivHouseholderQr().solve(relative);
    }
    control_points.rowwise() += origin;
  } else {
    control_points = basis.colPivHouseholderQr().solve(positions);
  }
  return BernsteinCurve(std::move(control_points), t0, t1);
}

absl::StatusOr<BayesianFit> FitBayesian(const Eigen::Ref<const Eigen::VectorXd>& times,
                                        const Positions& positions,
                                        const std::vector<Eigen::Matrix2d>& observation_covariances,
                                        double t0, double t1, const BayesianFitOptions& options) {
  const int degree = options.degree;
  const int free_points = options.fix_first_point ? degree : degree + 1;
  if (absl::Status status = CheckSamples(times, positions, degree, t0, t1, 0); !status.ok()) {
    return status;
  }
  const int dim = 2 * free_points;
  if (options.prior_covariance.rows() != dim || options.prior_covariance.cols() != dim) {
    return absl::InvalidArgumentError(
        absl::StrCat("prior covariance is ", options.prior_covariance.rows(), " x ",
                     options.prior_covariance.cols(), ", expected ", dim, " x ", dim));
  }
  if (observation_covariances.size() != static_cast<size_t>(times.size())) {
    return absl::InvalidArgumentError(absl::StrCat(
        observation_covariances.size(), " observation covariances for ", times.size(), " samples"));
  }
  const Eigen::LLT<Eigen::MatrixXd> prior(options.prior_covariance);
  if (prior.info() != Eigen::Success) {
    return absl::InvalidArgumentError("prior covariance is not positive definite");
  }
  const Eigen::MatrixXd basis = BernsteinBasisMatrix(degree, NormalizedTimes(times, t0, t1));
  const int first = options.fix_first_point ? 1 : 0;
  const Eigen::RowVector2d origin =
      options.fix_first_point ? Eigen::RowVector2d(positions.row(0)) : Eigen::RowVector2d::Zero();

  // Information form: A = Sigma_w^-1 + sum_t (phi_t phi_t^T) (x) S_t^-1, b = sum_t phi_t (x) S_t^-1
  // z_t.
  Eigen::MatrixXd information = prior.solve(Eigen::MatrixXd::Identity(dim, dim));
  Eigen::VectorXd projected = Eigen::VectorXd::Zero(dim);
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    const Eigen::LLT<Eigen::Matrix2d> noise(observation_covariances[i]);
    if (noise.info() != Eigen::Success || !observation_covariances[i].allFinite()) {
      return absl::InvalidArgumentError(
          absl::StrCat("sample ", i, ": observation covariance is not positive definite"));
    }
    const Eigen::Matrix2d noise_inverse = noise.solve(Eigen::Matrix2d::Identity());
    const Eigen::Vector2d z = (positions.row(i) - origin).transpose();
    const Eigen::Vector2d weighted_z = noise_inverse * z;
    for (int p = 0; p < free_points; ++p) {
      const double phi_p = basis(i, p + first);
      projected.segment<2>(2 * p) += phi_p * weighted_z;
      for (int q = 0; q < free_points; ++q) {
        information.block<2, 2>(2 * p, 2 * q) += phi_p * basis(i, q + first) * noise_inverse;
      }
    }
  }
  const Eigen::LLT<Eigen::MatrixXd> posterior(information);
  if (posterior.info() != Eigen::Success) {
    return absl::InternalError("posterior information matrix is not positive definite");
  }
  const Eigen::VectorXd mean = posterior.solve(projected);
  ControlPoints control_points = ControlPoints::Zero(degree + 1, 2);
  for (int p = 0; p < free_points; ++p) {
    control_points.row(p + first) = mean.segment<2>(2 * p).transpose();
  }
  control_points.rowwise() += origin;
  return BayesianFit{BernsteinCurve(std::move(control_points), t0, t1),
                     posterior.solve(Eigen::MatrixXd::Identity(dim, dim))};
}

}  // namespace trajbench::poly
