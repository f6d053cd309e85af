#include "datasets/analysis/type2_likelihood.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"

namespace trajbench::analysis {
namespace {

constexpr double kCoincidentRange = 1e-9;  // m

// Row of the latent vector [omega_x (N); omega_y (N); e_x; e_y] for basis row p and axis a.
int LatentIndex(int degree, int basis_row, int axis) {
  return basis_row < degree ? axis * degree + basis_row : 2 * degree + axis;
}

Eigen::Vector2d Perpendicular(const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); }

}  // namespace

absl::StatusOr<PreparedTrajectory> PrepareTrajectory(const AnalysisTrajectory& trajectory,
                                                     int degree, NoiseModelKind kind) {
  if (degree < 1 || degree > poly::kMaxBernsteinDegree) {
    return absl::InvalidArgumentError(
        absl::StrCat("degree ", degree, " is outside 1..", poly::kMaxBernsteinDegree));
  }
  const std::size_t steps = trajectory.times.size();
  if (steps < 2) {
    return absl::InvalidArgumentError(absl::StrCat("trajectory has ", steps, " steps; need >= 2"));
  }
  if (trajectory.positions.size() != steps) {
    return absl::InvalidArgumentError(
        absl::StrCat("positions has ", trajectory.positions.size(), " entries, times ", steps));
  }
  if (kind == NoiseModelKind::kPolar &&
      (trajectory.ego_positions.size() != steps || trajectory.ego_headings.size() != steps)) {
    return absl::InvalidArgumentError(
        absl::StrCat("polar noise model needs one ego pose per step: ego_positions has ",
                     trajectory.ego_positions.size(), ", ego_headings ",
                     trajectory.ego_headings.size(), ", times ", steps));
  }
  for (std::size_t t = 0; t < steps; ++t) {
    if (!std::isfinite(trajectory.times[t]) || !trajectory.positions[t].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("non-finite time or position at step ", t));
    }
    if (t > 0 && !(trajectory.times[t] > trajectory.times[t - 1])) {
      return absl::InvalidArgumentError(absl::StrCat("time does not increase at step ", t));
    }
    if (kind == NoiseModelKind::kPolar &&
        (!trajectory.ego_positions[t].allFinite() || !std::isfinite(trajectory.ego_headings[t]))) {
      return absl::InvalidArgumentError(absl::StrCat("non-finite ego pose at step ", t));
    }
  }
  const int count = static_cast<int>(steps);
  PreparedTrajectory prepared;
  prepared.kind = kind;
  const double t0 = trajectory.times.front();
  const double t1 = trajectory.times.back();
  prepared.times = Eigen::Map<const Eigen::VectorXd>(trajectory.times.data(), count);
  prepared.origin = trajectory.positions.front();
  prepared.basis.resize(degree + 1, count);
  prepared.offsets.resize(2, count);
  if (kind == NoiseModelKind::kPolar) {
    prepared.directions.resize(2, count);
    prepared.ranges.resize(count);
  }
  for (int t = 0; t < count; ++t) {
    const double tau = (trajectory.times[t] - t0) / (t1 - t0);
    const Eigen::VectorXd phi = poly::BernsteinBasis(degree, tau);
    prepared.basis.col(t).head(degree) = phi.tail(degree);
    prepared.basis(degree, t) = -1.0;
    prepared.offsets.col(t) = trajectory.positions[t] - prepared.origin;
    if (kind == NoiseModelKind::kPolar) {
      const Eigen::Vector2d relative = trajectory.positions[t] - trajectory.ego_positions[t];
      const double range = relative.norm();
      prepared.ranges(t) = range;
      prepared.directions.col(t) = range > kCoincidentRange
                                       ? Eigen::Vector2d(relative / range)
                                       : Eigen::Vector2d(std::cos(trajectory.ego_headings[t]),
                                                         std::sin(trajectory.ego_headings[t]));
    }
  }
  return prepared;
}

Type2Model::Type2Model(const Type2Parameters& parameters)
    : parameters_(parameters),
      prior_factor_(PriorCholesky(parameters)),
      ego_(DecodeEgoNoise(parameters)),
      polar_(DecodePolarNoise(parameters)),
      prior_gradient_(Eigen::MatrixXd::Zero(2 * parameters.degree, 2 * parameters.degree)) {}

Eigen::Matrix2d Type2Model::NoiseCovariance(const PreparedTrajectory& trajectory, int step) const {
  if (trajectory.kind == NoiseModelKind::kEgo) return poly::EgoPositionCovariance(ego_);
  const Eigen::Vector2d e = trajectory.directions.col(step);
  const Eigen::Vector2d across = Perpendicular(e);
  const double range = trajectory.ranges(step);
  const double tangential = polar_.sigma_psi * polar_.sigma_psi * range * range;
  Eigen::Matrix2d covariance =
      polar_.RadialVariance(range) * e * e.transpose() + tangential * across * across.transpose();
  covariance.diagonal().array() += polar_.sigma_c * polar_.sigma_c;
  return covariance;
}

void Type2Model::AccumulateNoiseGradient(const PreparedTrajectory& trajectory, int step,
                                         const Eigen::Matrix2d& gradient) {
  if (trajectory.kind == NoiseModelKind::kEgo) {
    noise_gradient_(0) += gradient(0, 0) + gradient(1, 1);
    noise_gradient_(1) += gradient(0, 1) + gradient(1, 0);
    return;
  }
  const Eigen::Vector2d e = trajectory.directions.col(step);
  const Eigen::Vector2d across = Perpendicular(e);
  const double range = trajectory.ranges(step);
  const double radial = e.dot(gradient * e);
  const double tangential = across.dot(gradient * across);
  noise_gradient_(0) += range * range * tangential;
  noise_gradient_(1) += radial;
  noise_gradient_(2) += range * radial;
  noise_gradient_(3) += range * range * radial;
  noise_gradient_(4) += radial + tangential;
}

double Type2Model::LogLikelihood(const PreparedTrajectory& trajectory, bool accumulate_gradient) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  const int degree = parameters_.degree;
  const int rows = degree + 1;
  const int latent = 2 * degree + 2;
  const int samples = static_cast<int>(trajectory.offsets.cols()) - 1;
  const auto phi = trajectory.basis.rightCols(samples);
  const auto z = trajectory.offsets.rightCols(samples);

  Eigen::Matrix3Xd precision(3, samples);  // (W_xx, W_xy, W_yy) per sample
  Eigen::Matrix3Xd covariance(3, samples);
  Eigen::Matrix2Xd weighted(2, samples);  // W_t z_t
  double quadratic = 0.0;
  double log_det_noise = 0.0;
  for (int j = 0; j < samples; ++j) {
    const Eigen::Matrix2d d = NoiseCovariance(trajectory, j + 1);
    const double det = d(0, 0) * d(1, 1) - d(0, 1) * d(0, 1);
    if (!(det > 0) || !(d(0, 0) > 0)) return kMinusInfinity;
    covariance.col(j) << d(0, 0), d(0, 1), d(1, 1);
    precision.col(j) << d(1, 1) / det, -d(0, 1) / det, d(0, 0) / det;
    const Eigen::Vector2d zj = z.col(j);
    weighted.col(j) << precision(0, j) * zj.x() + precision(1, j) * zj.y(),
        precision(1, j) * zj.x() + precision(2, j) * zj.y();
    quadratic += zj.dot(weighted.col(j));
    log_det_noise += std::log(det);
  }
  const Eigen::MatrixXd m_xx = phi * precision.row(0).asDiagonal() * phi.transpose();
  const Eigen::MatrixXd m_xy = phi * precision.row(1).asDiagonal() * phi.transpose();
  const Eigen::MatrixXd m_yy = phi * precision.row(2).asDiagonal() * phi.transpose();
  const Eigen::VectorXd y_x = phi * weighted.row(0).transpose();
  const Eigen::VectorXd y_y = phi * weighted.row(1).transpose();
  Eigen::MatrixXd m(latent, latent);
  Eigen::VectorXd y(latent);
  for (int p = 0; p < rows; ++p) {
    const int px = LatentIndex(degree, p, 0);
    const int py = LatentIndex(degree, p, 1);
    y(px) = y_x(p);
    y(py) = y_y(p);
    for (int q = 0; q < rows; ++q) {
      const int qx = LatentIndex(degree, q, 0);
      const int qy = LatentIndex(degree, q, 1);
      m(px, qx) = m_xx(p, q);
      m(px, qy) = m_xy(p, q);
      m(py, qx) = m_xy(p, q);
      m(py, qy) = m_yy(p, q);
    }
  }
  // L_P = blockdiag(L, chol(Sigma_o,0)).
  const Eigen::Matrix2d start = NoiseCovariance(trajectory, 0);
  if (!(start(0, 0) > 0)) return kMinusInfinity;
  const double l00 = std::sqrt(start(0, 0));
  const double l10 = start(0, 1) / l00;
  const double l11_squared = start(1, 1) - l10 * l10;
  if (!(l11_squared > 0)) return kMinusInfinity;
  Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(latent, latent);
  factor.topLeftCorner(2 * degree, 2 * degree) = prior_factor_;
  factor.bottomRightCorner<2, 2>() << l00, 0.0, l10, std::sqrt(l11_squared);

  Eigen::MatrixXd b = factor.transpose() * m * factor;
  b.diagonal().array() += 1.0;
  const Eigen::LLT<Eigen::MatrixXd> llt(b);
  if (llt.info() != Eigen::Success) return kMinusInfinity;
  const double log_det_b = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  beta_ = factor * llt.solve(factor.transpose() * y);
  const double log_likelihood = -0.5 * (quadratic - y.dot(beta_) + log_det_noise + log_det_b +
                                        2.0 * samples * std::log(2.0 * std::numbers::pi));
  if (!accumulate_gradient) return log_likelihood;

  const Eigen::MatrixXd posterior = factor * llt.solve(factor.transpose());
  const Eigen::VectorXd u = y - m * beta_;
  const Eigen::MatrixXd latent_gradient = 0.5 * (u * u.transpose() - m + m * posterior * m);
  prior_gradient_ += latent_gradient.topLeftCorner(2 * degree, 2 * degree);
  AccumulateNoiseGradient(trajectory, 0, latent_gradient.bottomRightCorner<2, 2>());

  Eigen::VectorXd beta_x(rows);
  Eigen::VectorXd beta_y(rows);
  Eigen::MatrixXd c_xx(rows, rows);
  Eigen::MatrixXd c_xy(rows, rows);
  Eigen::MatrixXd c_yy(rows, rows);
  for (int p = 0; p < rows; ++p) {
    beta_x(p) = beta_(LatentIndex(degree, p, 0));
    beta_y(p) = beta_(LatentIndex(degree, p, 1));
    for (int q = 0; q < rows; ++q) {
      c_xx(p, q) = posterior(LatentIndex(degree, p, 0), LatentIndex(degree, q, 0));
      c_xy(p, q) = posterior(LatentIndex(degree, p, 0), LatentIndex(degree, q, 1));
      c_yy(p, q) = posterior(LatentIndex(degree, p, 1), LatentIndex(degree, q, 1));
    }
  }
  const Eigen::RowVectorXd r_x = z.row(0) - beta_x.transpose() * phi;
  const Eigen::RowVectorXd r_y = z.row(1) - beta_y.transpose() * phi;
  const Eigen::RowVectorXd v_xx = (c_xx * phi).cwiseProduct(phi).colwise().sum();
  const Eigen::RowVectorXd v_xy = (c_xy * phi).cwiseProduct(phi).colwise().sum();
  const Eigen::RowVectorXd v_yy = (c_yy * phi).cwiseProduct(phi).colwise().sum();
  for (int j = 0; j < samples; ++j) {
    Eigen::Matrix2d w;
    w << precision(0, j), precision(1, j), precision(1, j), precision(2, j);
    Eigen::Matrix2d inner;
    inner << r_x(j) * r_x(j) - covariance(0, j) + v_xx(j),
        r_x(j) * r_y(j) - covariance(1, j) + v_xy(j), r_x(j) * r_y(j) - covariance(1, j) + v_xy(j),
        r_y(j) * r_y(j) - covariance(2, j) + v_yy(j);
    AccumulateNoiseGradient(trajectory, j + 1, 0.5 * w * inner * w);
  }
  return log_likelihood;
}

Eigen::VectorXd Type2Model::TakeGradient(double scale) {
  Eigen::VectorXd gradient(parameters_.values.size());
  const int size = 2 * parameters_.degree;
  const Eigen::MatrixXd factor_gradient = 2.0 * prior_gradient_ * prior_factor_;
  int next = 0;
  for (int column = 0; column < size; ++column) {
    for (int row = column; row < size; ++row) {
      gradient(next++) = row == column ? factor_gradient(row, column) * prior_factor_(row, column)
                                       : factor_gradient(row, column);
    }
  }
  if (parameters_.kind == NoiseModelKind::kEgo) {
    const double variance = ego_.sigma_diag * ego_.sigma_diag;
    const double ratio = std::tanh(parameters_.values(next + 1));
    gradient(next) =
        noise_gradient_(0) * 2.0 * variance + noise_gradient_(1) * 2.0 * variance * ratio;
    gradient(next + 1) = noise_gradient_(1) * variance * (1.0 - ratio * ratio);
  } else {
    gradient(next) = noise_gradient_(0) * 2.0 * polar_.sigma_psi * polar_.sigma_psi;
    gradient(next + 1) = noise_gradient_(1) * polar_.b0;
    gradient(next + 2) = noise_gradient_(2) * polar_.b1;
    gradient(next + 3) = noise_gradient_(3) * polar_.b2;
    gradient(next + 4) = noise_gradient_(4) * 2.0 * polar_.sigma_c * polar_.sigma_c;
  }
  prior_gradient_.setZero();
  noise_gradient_.setZero();
  return gradient * scale;
}

Type2Evaluation EvaluateType2(const Type2Parameters& parameters,
                              std::span<const PreparedTrajectory> trajectories) {
  Type2Model model(parameters);
  Type2Evaluation evaluation;
  for (const PreparedTrajectory& trajectory : trajectories) {
    evaluation.log_likelihood += model.LogLikelihood(trajectory, true);
  }
  evaluation.gradient = model.TakeGradient(1.0);
  return evaluation;
}

}  // namespace trajbench::analysis
