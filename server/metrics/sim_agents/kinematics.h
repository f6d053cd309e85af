// Finite-difference kinematics of the Sim Agents metrics (reference/waymo.md section 4): central
// differences padded at both ends, speeds and accelerations from positions and headings, and the
// validity that such a difference inherits from its two neighbours.
//
// All arithmetic is float32 because the Waymo reference computes these features in float32.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_KINEMATICS_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_KINEMATICS_H_

#include <cstdint>
#include <span>
#include <vector>

namespace trajbench::metrics {

// (angle + pi) floor-mod 2 pi - pi in float32, the reference's wrap into [-pi, pi).
float WrapAngle(float angle);

// out[i] = (values[i + 1] - values[i - 1]) / 2 for 0 < i < n - 1; out[0] = out[n - 1] = pad.
// A sequence of fewer than 3 values is all pad. `out` is resized to values.size().
void CentralDifference(std::span<const float> values, float pad, std::vector<float>* out);

// out[i] = values[i - 1] && values[i + 1] for 0 < i < n - 1, false at both ends.
void CentralLogicalAnd(std::span<const uint8_t> values, std::vector<uint8_t>* out);

struct KinematicFeatures {
  std::vector<float> linear_speed;          // |cd(x, y, z)| / dt, m/s
  std::vector<float> linear_acceleration;   // cd(linear_speed) / dt, m/s^2
  std::vector<float> angular_speed;         // wrap(2 cd(heading)) / 2 / dt, rad/s
  std::vector<float> angular_acceleration;  // wrap(2 cd(per-step angular change)) / 2 / dt^2
};

// The four kinematic features of one trajectory (equal-length arrays), NaN where a central
// difference lacks a neighbour (speeds lose both end steps, accelerations the two steps at each
// end). Float32 throughout; dt^2 is rounded to float32 once, as the reference's divisor is.
void ComputeKinematicFeatures(std::span<const float> x, std::span<const float> y,
                              std::span<const float> z, std::span<const float> heading, float dt,
                              KinematicFeatures* out);

// Speed and acceleration validity of a trajectory from its validity: the central AND once for
// speeds and twice for accelerations.
void ComputeKinematicValidity(std::span<const uint8_t> valid, std::vector<uint8_t>* speed_valid,
                              std::vector<uint8_t>* acceleration_valid);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_KINEMATICS_H_
