#include "datasets/poly/rts_smoother.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace trajbench::poly {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

// F_t = [[1, dt, dt^2 / 2], [0, 1, dt], [0, 0, 1]] (x) I2.
Matrix6d Transition(double dt) {
  Matrix6d f = Matrix6d::Identity();
  for (int axis = 0; axis < 2; ++axis) {
    f(axis, 2 + axis) = dt;
    f(axis, 4 + axis) = 0.5 * dt * dt;
    f(2 + axis, 4 + axis) = dt;
  }
  return f;
}

// Q_t = q [[dt^5 / 20, dt^4 / 8, dt^3 / 6], [dt^4 / 8, dt^3 / 3, dt^2 / 2],
//          [dt^3 / 6, dt^2 / 2, dt]] (x) I2.
Matrix6d ProcessNoise(double dt, double q) {
  const double dt2 = dt * dt;
  const double dt3 = dt2 * dt;
  const double dt4 = dt3 * dt;
  const double dt5 = dt4 * dt;
  Eigen::Matrix3d block;
  block << dt5 / 20.0, dt4 / 8.0, dt3 / 6.0,  //
      dt4 / 8.0, dt3 / 3.0, dt2 / 2.0,        //
      dt3 / 6.0, dt2 / 2.0, dt;
  Matrix6d noise = Matrix6d::Zero();
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      for (int axis = 0; axis < 2; ++axis) {
        noise(2 * row + axis, 2 * col + axis) = q * block(row, col);
      }
    }
  }
  return noise;
}

bool IsValid(const RtsObservations& observations, std::size_t step) {
  return observations.valid.empty() || observations.valid[step];
}

// Kalman update with H = [I_kObs 0]: the observation is the leading kObs state components.
// Joseph form, so that the covariance stays symmetric positive definite.
template <int kObs>
void Update(const Eigen::Matrix<double, kObs, 1>& observation,
            const Eigen::Matrix<double, kObs, 1>& variances, RtsState& state,
            RtsCovariance& covariance) {
  const Eigen::Matrix<double, kObs, kObs> innovation_covariance =
      covariance.template topLeftCorner<kObs, kObs>() +
      Eigen::Matrix<double, kObs, kObs>(variances.asDiagonal());
  // K = P H^T S^-1 = (S^-1 H P)^T, and H P is the top kObs rows of P.
  const Eigen::Matrix<double, 6, kObs> gain =
      innovation_covariance.llt().solve(covariance.template topRows<kObs>()).transpose();
  state += gain * (observation - state.template head<kObs>());
  Matrix6d keep = Matrix6d::Identity();
  keep.template leftCols<kObs>() -= gain;
  covariance =
      keep * covariance * keep.transpose() + gain * variances.asDiagonal() * gain.transpose();
}

template <int kObs>
Eigen::Matrix<double, kObs, 1> Observation(const RtsObservations& observations, std::size_t step) {
  if constexpr (kObs == 2) {
    return observations.positions[step];
  } else {
    Eigen::Vector4d z;
    z << observations.positions[step], observations.velocities[step];
    return z;
  }
}

// Forward (filter) and backward (RTS) passes. The output vectors first receive the filtered
// estimates, which the backward pass overwrites in place with the smoothed ones; the one-step
// predictions are recomputed there instead of stored.
template <int kObs>
absl::Status Smooth(const RtsObservations& observations, const Eigen::Vector4d& all_variances,
                    double q, RtsSmoothedTrack& track) {
  const Eigen::Matrix<double, kObs, 1> variances = all_variances.head<kObs>();
  const std::size_t n = observations.timestamps.size();
  const std::size_t first = track.first_step;

  RtsState state = RtsState::Zero();
  state.head<kObs>() = Observation<kObs>(observations, first);
  RtsCovariance covariance =
      RtsCovariance(RtsState::Constant(kRtsUnobservedInitialVariance).asDiagonal());
  covariance.topLeftCorner<kObs, kObs>() = variances.asDiagonal();
  track.states[first] = state;
  track.covariances[first] = covariance;

  for (std::size_t step = first + 1; step < n; ++step) {
    const double dt = observations.timestamps[step] - observations.timestamps[step - 1];
    const Matrix6d transition = Transition(dt);
    state = transition * state;
    covariance = transition * covariance * transition.transpose() + ProcessNoise(dt, q);
    if (IsValid(observations, step)) {
      Update<kObs>(Observation<kObs>(observations, step), variances, state, covariance);
    }
    if (!covariance.allFinite()) {
      return absl::OutOfRangeError(
          absl::StrCat("step ", step, ": covariance overflow after a gap of ", dt, " s"));
    }
    track.states[step] = state;
    track.covariances[step] = covariance;
  }

  for (std::size_t step = n - 1; step > first; --step) {
    const std::size_t prev = step - 1;
    const double dt = observations.timestamps[step] - observations.timestamps[prev];
    const Matrix6d transition = Transition(dt);
    const RtsCovariance& filtered_covariance = track.covariances[prev];
    const RtsState predicted_state = transition * track.states[prev];
    const RtsCovariance predicted_covariance =
        transition * filtered_covariance * transition.transpose() + ProcessNoise(dt, q);
    const Eigen::LLT<RtsCovariance> predicted_factor(predicted_covariance);
    if (predicted_factor.info() != Eigen::Success) {
      return absl::InternalError(
          absl::StrCat("step ", step, ": predicted covariance is not positive definite"));
    }
    // C = P F^T P_pred^-1 = (P_pred^-1 F P)^T, P and P_pred being symmetric.
    const Matrix6d smoother_gain =
        predicted_factor.solve(transition * filtered_covariance).transpose();
    track.states[prev] += smoother_gain * (track.states[step] - predicted_state);
    track.covariances[prev] += smoother_gain * (track.covariances[step] - predicted_covariance) *
                               smoother_gain.transpose();
  }
  return absl::OkStatus();
}

}  // namespace

Eigen::Vector4d RtsObservationNoise(scene::DatasetId dataset, bool is_ego) {
  // A2 and WO share one row of the table; a new dataset needs its own (-Wswitch points here).
  switch (dataset) {
    case scene::DatasetId::kArgoverse2:
    case scene::DatasetId::kWaymo:
      break;
  }
  return is_ego ? Eigen::Vector4d(0.005, 0.005, 0.1, 0.1) : Eigen::Vector4d(0.01, 0.01, 1.0, 1.0);
}

absl::Status ValidateTimestamps(std::span<const double> timestamps) {
  for (std::size_t step = 0; step < timestamps.size(); ++step) {
    if (!std::isfinite(timestamps[step])) {
      return absl::InvalidArgumentError(absl::StrCat("step ", step, ": non-finite timestamp"));
    }
    if (step > 0 && !(timestamps[step] > timestamps[step - 1])) {
      return absl::InvalidArgumentError(
          absl::StrCat("step ", step, ": timestamp ", timestamps[step],
                       " s is not after the previous one (", timestamps[step - 1], " s)"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateRtsObservations(const RtsObservations& observations) {
  const std::size_t n = observations.timestamps.size();
  if (observations.positions.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat(observations.positions.size(), " positions for ", n, " timestamps"));
  }
  if (!observations.velocities.empty() && observations.velocities.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat(observations.velocities.size(), " velocities for ", n, " timestamps"));
  }
  if (!observations.valid.empty() && observations.valid.size() != n) {
    return absl::InvalidArgumentError(
        absl::StrCat(observations.valid.size(), " validity flags for ", n, " timestamps"));
  }
  if (absl::Status status = ValidateTimestamps(observations.timestamps); !status.ok()) {
    return status;
  }
  for (std::size_t step = 0; step < n; ++step) {
    if (!IsValid(observations, step)) continue;
    if (!observations.positions[step].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("step ", step, ": non-finite position"));
    }
    if (!observations.velocities.empty() && !observations.velocities[step].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("step ", step, ": non-finite velocity"));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<RtsSmoothedTrack> RtsSmooth(const RtsObservations& observations,
                                           const Eigen::Vector4d& observation_variances,
                                           double process_noise_intensity) {
  if (absl::Status status = ValidateRtsObservations(observations); !status.ok()) return status;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(observation_variances(i)) || !(observation_variances(i) > 0.0)) {
      return absl::InvalidArgumentError(absl::StrCat("observation variance ", i, " is ",
                                                     observation_variances(i),
                                                     "; it must be finite and positive"));
    }
  }
  if (!std::isfinite(process_noise_intensity) || process_noise_intensity < 0.0) {
    return absl::InvalidArgumentError(absl::StrCat("process noise intensity q is ",
                                                   process_noise_intensity,
                                                   "; it must be finite and non-negative"));
  }
  const std::size_t n = observations.timestamps.size();
  std::size_t first = 0;
  while (first < n && !IsValid(observations, first)) ++first;
  if (first == n) {
    return absl::InvalidArgumentError(absl::StrCat("no valid step among ", n, " steps"));
  }

  RtsSmoothedTrack track;
  track.first_step = first;
  track.states.assign(n, RtsState::Constant(std::numeric_limits<double>::quiet_NaN()));
  track.covariances.assign(n, RtsCovariance::Constant(std::numeric_limits<double>::quiet_NaN()));
  const absl::Status status =
      observations.velocities.empty()
          ? Smooth<2>(observations, observation_variances, process_noise_intensity, track)
          : Smooth<4>(observations, observation_variances, process_noise_intensity, track);
  if (!status.ok()) return status;
  return track;
}

}  // namespace trajbench::poly
