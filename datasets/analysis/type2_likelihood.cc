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

// Index in the blocked latent order [omega_x (N), e_x, omega_y (N), e_y] of entry i of omega in
// axis order [omega_x (N), omega_y (N)].
int BlockedIndex(int degree, int axis_index) {
  return axis_index < degree ? axis_index : axis_index + 1;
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
  const auto phi = prepared.basis.rightCols(count - 1);
  const auto z = prepared.offsets.rightCols(count - 1);
  prepared.gram = phi * phi.transpose();
  prepared.basis_offsets = phi * z.transpose();
  prepared.offset_moments = z * z.transpose();
  return prepared;
}

Type2Model::Type2Model(const Type2Parameters& parameters)
    : parameters_(parameters),
      rows_(parameters.degree + 1),
      prior_factor_(PriorCholesky(parameters)),
      ego_(DecodeEgoNoise(parameters)),
      polar_(DecodePolarNoise(parameters)) {
  const int degree = parameters_.degree;
  const int latent = 2 * rows_;
  factor_ = Eigen::MatrixXd::Zero(latent, latent);
  for (int column = 0; column < 2 * degree; ++column) {
    for (int row = column; row < 2 * degree; ++row) {
      factor_(BlockedIndex(degree, row), BlockedIndex(degree, column)) = prior_factor_(row, column);
    }
  }
  m_.resize(latent, latent);
  factor_m_.resize(latent, latent);
  b_.resize(latent, latent);
  // Sizes the factorisation's storage; computing it (of the identity) also sets its state, which
  // a size-only LLT leaves undefined for the assignment to read.
  b_cholesky_.compute(Eigen::MatrixXd::Identity(latent, latent));
  factor_solved_.resize(latent, latent);
  posterior_.resize(latent, latent);
  latent_step_.resize(latent, latent);
  latent_gradient_ = Eigen::MatrixXd::Zero(latent, latent);
  y_.resize(latent);
  solved_.resize(latent);
  beta_.resize(latent);
  u_.resize(latent);
  posterior_mean_.resize(latent);
  packed_.resize(rows_ * (rows_ + 1) / 2, 3);
  if (parameters_.kind == NoiseModelKind::kEgo) {
    ego_covariance_ = poly::EgoPositionCovariance(ego_);
    const double det = ego_covariance_(0, 0) * ego_covariance_(1, 1) -
                       ego_covariance_(0, 1) * ego_covariance_(1, 0);
    ego_positive_ = det > 0 && ego_covariance_(0, 0) > 0;
    if (ego_positive_) {
      ego_precision_ << ego_covariance_(1, 1) / det, -ego_covariance_(0, 1) / det,
          -ego_covariance_(0, 1) / det, ego_covariance_(0, 0) / det;
      ego_log_det_ = std::log(det);
    }
  }
}

void Type2Model::ReserveSamples(int samples) {
  if (covariance_.cols() >= samples) return;
  covariance_.resize(3, samples);
  precision_.resize(3, samples);
  weighted_.resize(2, samples);
  residual_.resize(2, samples);
  variance_.resize(3, samples);
  products_.resize(rows_ * (rows_ + 1) / 2, samples);
}

Eigen::Matrix2d Type2Model::NoiseCovariance(const PreparedTrajectory& trajectory, int step) const {
  if (trajectory.kind == NoiseModelKind::kEgo) return ego_covariance_;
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

bool Type2Model::AssembleNoise(const PreparedTrajectory& trajectory, double& quadratic,
                               double& log_det) {
  const int rows = rows_;
  const int samples = static_cast<int>(trajectory.offsets.cols()) - 1;
  if (trajectory.kind == NoiseModelKind::kEgo) {
    if (!ego_positive_) return false;
    const Eigen::Matrix2d& w = ego_precision_;
    quadratic = w.cwiseProduct(trajectory.offset_moments).sum();
    log_det = samples * ego_log_det_;
    m_.topLeftCorner(rows, rows) = w(0, 0) * trajectory.gram;
    m_.topRightCorner(rows, rows) = w(0, 1) * trajectory.gram;
    m_.bottomLeftCorner(rows, rows) = w(0, 1) * trajectory.gram;
    m_.bottomRightCorner(rows, rows) = w(1, 1) * trajectory.gram;
    y_.head(rows).noalias() = trajectory.basis_offsets * w.col(0);
    y_.tail(rows).noalias() = trajectory.basis_offsets * w.col(1);
    return true;
  }
  ReserveSamples(samples);
  quadratic = 0.0;
  log_det = 0.0;
  for (int j = 0; j < samples; ++j) {
    const Eigen::Matrix2d d = NoiseCovariance(trajectory, j + 1);
    const double det = d(0, 0) * d(1, 1) - d(0, 1) * d(0, 1);
    if (!(det > 0) || !(d(0, 0) > 0)) return false;
    covariance_.col(j) << d(0, 0), d(0, 1), d(1, 1);
    precision_.col(j) << d(1, 1) / det, -d(0, 1) / det, d(0, 0) / det;
    const Eigen::Vector2d zj = trajectory.offsets.col(j + 1);
    weighted_.col(j) << precision_(0, j) * zj.x() + precision_(1, j) * zj.y(),
        precision_(1, j) * zj.x() + precision_(2, j) * zj.y();
    quadratic += zj.dot(weighted_.col(j));
    log_det += std::log(det);
  }
  const auto phi = trajectory.basis.rightCols(samples);
  for (int j = 0; j < samples; ++j) {
    int next = 0;
    for (int q = 0; q < rows; ++q) {
      for (int p = q; p < rows; ++p) products_(next++, j) = phi(p, j) * phi(q, j);
    }
  }
  packed_.noalias() = products_.leftCols(samples) * precision_.leftCols(samples).transpose();
  int next = 0;
  for (int q = 0; q < rows; ++q) {
    for (int p = q; p < rows; ++p, ++next) {
      m_(p, q) = m_(q, p) = packed_(next, 0);
      m_(p, rows + q) = m_(q, rows + p) = m_(rows + p, q) = m_(rows + q, p) = packed_(next, 1);
      m_(rows + p, rows + q) = m_(rows + q, rows + p) = packed_(next, 2);
    }
  }
  y_.head(rows).noalias() = phi * weighted_.row(0).head(samples).transpose();
  y_.tail(rows).noalias() = phi * weighted_.row(1).head(samples).transpose();
  return true;
}

bool Type2Model::SetStartFactor(const PreparedTrajectory& trajectory) {
  const Eigen::Matrix2d start = NoiseCovariance(trajectory, 0);
  if (!(start(0, 0) > 0)) return false;
  const double l00 = std::sqrt(start(0, 0));
  const double l10 = start(0, 1) / l00;
  const double l11_squared = start(1, 1) - l10 * l10;
  if (!(l11_squared > 0)) return false;
  const int ex = rows_ - 1;
  const int ey = 2 * rows_ - 1;
  factor_(ex, ex) = l00;
  factor_(ey, ex) = l10;
  factor_(ey, ey) = std::sqrt(l11_squared);
  return true;
}

double Type2Model::LogLikelihood(const PreparedTrajectory& trajectory, bool accumulate_gradient) {
  constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
  const int degree = parameters_.degree;
  const int rows = rows_;
  const int samples = static_cast<int>(trajectory.offsets.cols()) - 1;
  double quadratic = 0.0;
  double log_det_noise = 0.0;
  if (!AssembleNoise(trajectory, quadratic, log_det_noise)) return kMinusInfinity;
  if (!SetStartFactor(trajectory)) return kMinusInfinity;

  factor_m_.noalias() = factor_.transpose() * m_;
  b_.noalias() = factor_m_ * factor_;
  b_.diagonal().array() += 1.0;
  b_cholesky_.compute(b_);
  if (b_cholesky_.info() != Eigen::Success) return kMinusInfinity;
  const auto lower = b_cholesky_.matrixL();
  const double log_det_b = 2.0 * b_cholesky_.matrixLLT().diagonal().array().log().sum();
  solved_.noalias() = factor_.transpose() * y_;
  lower.solveInPlace(solved_);
  const double explained = solved_.squaredNorm();
  b_cholesky_.matrixU().solveInPlace(solved_);
  beta_.noalias() = factor_ * solved_;
  posterior_mean_.head(degree) = beta_.head(degree);
  posterior_mean_.segment(degree, degree) = beta_.segment(rows, degree);
  posterior_mean_(2 * degree) = beta_(rows - 1);
  posterior_mean_(2 * degree + 1) = beta_(2 * rows - 1);
  const double log_likelihood = -0.5 * (quadratic - explained + log_det_noise + log_det_b +
                                        2.0 * samples * std::log(2.0 * std::numbers::pi));
  if (!accumulate_gradient) return log_likelihood;

  factor_solved_ = factor_.transpose();
  lower.solveInPlace(factor_solved_);
  posterior_.noalias() = factor_solved_.transpose() * factor_solved_;
  lower.solveInPlace(factor_m_);
  latent_step_.noalias() = factor_m_.transpose() * factor_m_;
  u_ = y_;
  u_.noalias() -= m_ * beta_;
  latent_step_.noalias() += u_ * u_.transpose();
  latent_step_ -= m_;
  latent_step_ *= 0.5;
  latent_gradient_ += latent_step_;
  const int ex = rows - 1;
  const int ey = 2 * rows - 1;
  Eigen::Matrix2d start_gradient;
  start_gradient << latent_step_(ex, ex), latent_step_(ex, ey), latent_step_(ey, ex),
      latent_step_(ey, ey);
  AccumulateNoiseGradient(trajectory, 0, start_gradient);
  AccumulateSampleGradients(trajectory);
  return log_likelihood;
}

void Type2Model::AccumulateSampleGradients(const PreparedTrajectory& trajectory) {
  const int rows = rows_;
  const int samples = static_cast<int>(trajectory.offsets.cols()) - 1;
  const auto beta_x = beta_.head(rows);
  const auto beta_y = beta_.tail(rows);
  const auto c_xx = posterior_.topLeftCorner(rows, rows);
  const auto c_xy = posterior_.topRightCorner(rows, rows);
  const auto c_yy = posterior_.bottomRightCorner(rows, rows);
  if (trajectory.kind == NoiseModelKind::kEgo) {
    // Summed over t with W, D constant: sum r_t r_t^T = Z2 - A - A^T + Q^T G Q with
    // Q = [beta_x, beta_y], A_ab = (sum phi_t z_a,t) . beta_b; sum Psi_t^T C Psi_t has entries
    // trace(C_ab G).
    const Eigen::Matrix<double, Eigen::Dynamic, 2>& offsets = trajectory.basis_offsets;
    const Eigen::MatrixXd& gram = trajectory.gram;
    Eigen::Matrix2d cross;
    cross << offsets.col(0).dot(beta_x), offsets.col(0).dot(beta_y), offsets.col(1).dot(beta_x),
        offsets.col(1).dot(beta_y);
    const double fitted_xx = beta_x.dot(gram * beta_x);
    const double fitted_xy = beta_x.dot(gram * beta_y);
    const double fitted_yy = beta_y.dot(gram * beta_y);
    Eigen::Matrix2d inner = trajectory.offset_moments - cross - cross.transpose() -
                            static_cast<double>(samples) * ego_covariance_;
    inner(0, 0) += fitted_xx + c_xx.cwiseProduct(gram).sum();
    inner(0, 1) += fitted_xy + c_xy.cwiseProduct(gram).sum();
    inner(1, 0) += fitted_xy + c_xy.cwiseProduct(gram).sum();
    inner(1, 1) += fitted_yy + c_yy.cwiseProduct(gram).sum();
    AccumulateNoiseGradient(trajectory, 0, 0.5 * ego_precision_ * inner * ego_precision_);
    return;
  }
  const auto phi = trajectory.basis.rightCols(samples);
  const auto z = trajectory.offsets.rightCols(samples);
  residual_.leftCols(samples).row(0).noalias() = z.row(0) - beta_x.transpose() * phi;
  residual_.leftCols(samples).row(1).noalias() = z.row(1) - beta_y.transpose() * phi;
  // phi_t^T C_ab phi_t = sum over p >= q of (phi_p phi_q)_t times C_ab(p, p) on the diagonal and
  // C_ab(p, q) + C_ab(q, p) below it.
  int next = 0;
  for (int q = 0; q < rows; ++q) {
    for (int p = q; p < rows; ++p, ++next) {
      const double twice = p == q ? 0.5 : 1.0;
      packed_(next, 0) = twice * (c_xx(p, q) + c_xx(q, p));
      packed_(next, 1) = twice * (c_xy(p, q) + c_xy(q, p));
      packed_(next, 2) = twice * (c_yy(p, q) + c_yy(q, p));
    }
  }
  variance_.leftCols(samples).noalias() = packed_.transpose() * products_.leftCols(samples);
  for (int j = 0; j < samples; ++j) {
    Eigen::Matrix2d w;
    w << precision_(0, j), precision_(1, j), precision_(1, j), precision_(2, j);
    const double rx = residual_(0, j);
    const double ry = residual_(1, j);
    const double off = rx * ry - covariance_(1, j) + variance_(1, j);
    Eigen::Matrix2d inner;
    inner << rx * rx - covariance_(0, j) + variance_(0, j), off, off,
        ry * ry - covariance_(2, j) + variance_(2, j);
    AccumulateNoiseGradient(trajectory, j + 1, 0.5 * w * inner * w);
  }
}

Eigen::VectorXd Type2Model::TakeGradient(double scale) {
  const int degree = parameters_.degree;
  const int size = 2 * degree;
  Eigen::MatrixXd prior_gradient(size, size);
  for (int column = 0; column < size; ++column) {
    for (int row = 0; row < size; ++row) {
      prior_gradient(row, column) =
          latent_gradient_(BlockedIndex(degree, row), BlockedIndex(degree, column));
    }
  }
  Eigen::VectorXd gradient(parameters_.values.size());
  const Eigen::MatrixXd factor_gradient = 2.0 * prior_gradient * prior_factor_;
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
  latent_gradient_.setZero();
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
