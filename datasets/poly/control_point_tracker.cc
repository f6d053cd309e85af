#include "datasets/poly/control_point_tracker.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"

namespace trajbench::poly {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using StateMatrix = Eigen::Matrix<double, 6, 2>;  // column-major: [x_0..x_5, y_0..y_5]

// BernsteinBasis(5, tau) in a fixed-size vector, for the per-step loop.
Vector6 Basis(double tau) {
  static constexpr std::array<double, 6> kBinomial = {1, 5, 10, 10, 5, 1};
  Vector6 phi;
  for (int n = 0; n <= kTrackerDegree; ++n) {
    double value = kBinomial[n];
    for (int i = 0; i < n; ++i) value *= tau;
    for (int i = n; i < kTrackerDegree; ++i) value *= 1.0 - tau;
    phi(n) = value;
  }
  return phi;
}

// A (x) I_2 in the blocked layout: the same 6 x 6 matrix for the x and the y block.
TrackerCovariance BlockDiagonal(const Matrix6& a) {
  TrackerCovariance k = TrackerCovariance::Zero();
  k.topLeftCorner<6, 6>() = a;
  k.bottomRightCorner<6, 6>() = a;
  return k;
}

// The observation reads only the last two control points of each block: phi(1) = e_5 and
// phi'(1) = 5 (e_5 - e_4). Their indices in the blocked state.
constexpr std::array<int, 4> kObserved = {4, 5, 10, 11};

// Kalman update with the first `Rows` rows of the (position, velocity) observation, using only the
// four observed state columns (H P H^T and P H^T without the zero columns of H).
template <int Rows>
void KalmanUpdate(const Eigen::Matrix<double, 2, 6>& observe, const TrackerObservation& observation,
                  TrackerState& state, TrackerCovariance& covariance) {
  // h maps (x_4, x_5, y_4, y_5) to (px, py[, vx, vy]).
  Eigen::Matrix<double, Rows, 4> h = Eigen::Matrix<double, Rows, 4>::Zero();
  for (int block = 0; block < Rows / 2; ++block) {
    h.template block<1, 2>(2 * block, 0) = observe.row(block).template tail<2>();
    h.template block<1, 2>(2 * block + 1, 2) = observe.row(block).template tail<2>();
  }
  Eigen::Matrix<double, 12, 4> p_observed;
  Eigen::Vector4d x_observed;
  for (int k = 0; k < 4; ++k) {
    p_observed.col(k) = covariance.col(kObserved[k]);
    x_observed(k) = state(kObserved[k]);
  }
  Eigen::Matrix<double, 4, 4> p_oo;
  for (int k = 0; k < 4; ++k) p_oo.row(k) = p_observed.row(kObserved[k]);
  Eigen::Matrix<double, Rows, 1> z;
  z.template head<2>() = observation.position;
  if constexpr (Rows == 4) z.template tail<2>() = observation.velocity;
  const Eigen::Matrix<double, 12, Rows> ph = p_observed * h.transpose();
  const Eigen::Matrix<double, Rows, Rows> s =
      h * p_oo * h.transpose() + observation.covariance.template topLeftCorner<Rows, Rows>();
  const Eigen::Matrix<double, 12, Rows> gain = ph * s.inverse();
  state += gain * (z - h * x_observed);
  covariance.noalias() -= gain * ph.transpose();
  // Keep P exactly symmetric: round-off asymmetry grows over hundreds of steps otherwise.
  covariance = 0.5 * (covariance + covariance.transpose()).eval();
}

absl::Status CheckObservation(const TrackerObservation& observation, size_t index) {
  if (!std::isfinite(observation.time)) {
    return absl::InvalidArgumentError(absl::StrCat("step ", index, ": non-finite time"));
  }
  if (!observation.valid) return absl::OkStatus();
  if (!observation.position.allFinite() ||
      (observation.has_velocity && !observation.velocity.allFinite()) ||
      !observation.covariance.allFinite()) {
    return absl::InvalidArgumentError(
        absl::StrCat("step ", index, ": non-finite position, velocity or covariance"));
  }
  return absl::OkStatus();
}

}  // namespace

TrackerCovariance DefaultTrackerInitialCovariance(double window) {
  constexpr double kSigmaPosition = 3.0;
  constexpr double kSigmaVelocity = 30.0;
  constexpr double kSigmaAcceleration = 10.0;
  constexpr double kJitter = 10.0;
  const int n_max = kTrackerDegree;
  // Control points of the error curves e(tau) for t - t_1 = -window (1 - tau): a constant offset,
  // the velocity term -window (1 - tau) and the acceleration term window^2 (1 - tau)^2 / 2, whose
  // Bernstein coefficients are 1, -window (N - n) / N and window^2 C(N - n, 2) / (2 C(N, 2)).
  Vector6 offset = Vector6::Ones();
  Vector6 velocity;
  Vector6 acceleration;
  for (int n = 0; n <= n_max; ++n) {
    velocity(n) = -window * (n_max - n) / n_max;
    acceleration(n) = 0.5 * window * window * Binomial(n_max - n, 2) / Binomial(n_max, 2);
  }
  const Matrix6 per_axis =
      kSigmaPosition * kSigmaPosition * offset * offset.transpose() +
      kSigmaVelocity * kSigmaVelocity * velocity * velocity.transpose() +
      kSigmaAcceleration * kSigmaAcceleration * acceleration * acceleration.transpose() +
      kJitter * Matrix6::Identity();
  return BlockDiagonal(per_axis);
}

ControlPointTracker::ControlPointTracker(const ControlPointTrackerOptions& options)
    : options_(options) {
  observe_.row(0) = BernsteinBasis(kTrackerDegree, 1.0).transpose();
  observe_.row(1) = BernsteinBasisDerivative(kTrackerDegree, 1.0, 1).transpose() / options.window;
  Matrix6 q = Matrix6::Zero();
  for (int n = 0; n < 6; ++n) q(n, n) = options.process_noise[n];
  process_noise_ = BlockDiagonal(q);
}

void ControlPointTracker::Step(const TrackerObservation& observation) {
  if (initialized_ && observation.time - last_update_time_ >= options_.window) {
    initialized_ = false;
  }
  if (!initialized_) {
    if (observation.valid) {
      Initialize(observation);
      Update(observation);
    }
    return;
  }
  Predict(observation.time - time_);
  time_ = observation.time;
  if (observation.valid) Update(observation);
}

BernsteinCurve ControlPointTracker::Curve() const {
  ControlPoints points = Eigen::Map<const StateMatrix>(state_.data());
  return BernsteinCurve(std::move(points), time_ - options_.window, time_);
}

void ControlPointTracker::Initialize(const TrackerObservation& observation) {
  const Eigen::Vector2d velocity =
      observation.has_velocity ? observation.velocity : Eigen::Vector2d::Zero();
  Eigen::Map<StateMatrix> points(state_.data());
  for (int n = 0; n <= kTrackerDegree; ++n) {
    const double before = options_.window * (kTrackerDegree - n) / kTrackerDegree;
    points.row(n) = (observation.position - before * velocity).transpose();
  }
  covariance_ = options_.initial_covariance;
  time_ = observation.time;
  initialized_ = true;
}

void ControlPointTracker::Predict(double dt) {
  const Matrix6& transition = Transition(dt);
  Eigen::Map<StateMatrix> points(state_.data());
  // The zero-mean prior Sigma_P is about the shape of the new curve, not its place: shift the
  // curve so that the new window's start point is the origin, transition, and shift back.
  const Eigen::RowVector2d anchor = Basis(dt / options_.window).transpose() * points;
  points = (transition * (points.rowwise() - anchor)).eval();
  points.rowwise() += anchor;
  // The process noise enters before the re-parametrisation: F (P + Q) F^T, block by block.
  covariance_ += process_noise_;
  const Matrix6 xx = transition * covariance_.topLeftCorner<6, 6>() * transition.transpose();
  const Matrix6 xy = transition * covariance_.topRightCorner<6, 6>() * transition.transpose();
  const Matrix6 yy = transition * covariance_.bottomRightCorner<6, 6>() * transition.transpose();
  covariance_.topLeftCorner<6, 6>() = xx;
  covariance_.topRightCorner<6, 6>() = xy;
  covariance_.bottomLeftCorner<6, 6>() = xy.transpose();
  covariance_.bottomRightCorner<6, 6>() = yy;
}

void ControlPointTracker::Update(const TrackerObservation& observation) {
  if (observation.has_velocity) {
    KalmanUpdate<4>(observe_, observation, state_, covariance_);
  } else {
    KalmanUpdate<2>(observe_, observation, state_, covariance_);
  }
  last_update_time_ = observation.time;
}

const Eigen::Matrix<double, 6, 6>& ControlPointTracker::Transition(double dt) {
  if (dt == cached_dt_) return cached_transition_;
  const double shift = dt / options_.window;
  Matrix6 old_grid;
  Matrix6 new_grid;
  for (int n = 0; n <= kTrackerDegree; ++n) {
    const double tau = n * (1.0 - shift) / kTrackerDegree;
    new_grid.row(n) = Basis(tau).transpose();
    old_grid.row(n) = Basis(tau + shift).transpose();
  }
  const Matrix6 normal = new_grid.transpose() * new_grid + Matrix6::Identity() / options_.sigma_p;
  cached_transition_ = normal.ldlt().solve(new_grid.transpose() * old_grid);
  cached_dt_ = dt;
  return cached_transition_;
}

absl::StatusOr<TrackedHistory> TrackHistory(const std::vector<TrackerObservation>& observations,
                                            const ControlPointTrackerOptions& options) {
  if (!(options.window > 0) || !std::isfinite(options.window)) {
    return absl::InvalidArgumentError(
        absl::StrCat("tracker window ", options.window, " s is not positive"));
  }
  for (size_t i = 0; i < observations.size(); ++i) {
    if (absl::Status status = CheckObservation(observations[i], i); !status.ok()) return status;
    if (i > 0 && !(observations[i].time > observations[i - 1].time)) {
      return absl::InvalidArgumentError(absl::StrCat("step ", i, ": time ", observations[i].time,
                                                     " does not follow ",
                                                     observations[i - 1].time));
    }
  }
  ControlPointTracker tracker(options);
  int updates = 0;
  for (const TrackerObservation& observation : observations) {
    tracker.Step(observation);
    if (observation.valid) ++updates;
  }
  if (!tracker.initialized()) {
    return absl::InvalidArgumentError("no valid observation within the last tracking window");
  }
  return TrackedHistory{tracker.Curve(), tracker.covariance(), updates};
}

}  // namespace trajbench::poly
