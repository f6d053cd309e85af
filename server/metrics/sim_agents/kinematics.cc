#include "server/metrics/sim_agents/kinematics.h"

#include <cmath>
#include <limits>

namespace trajbench::metrics {
namespace {

constexpr float kPi = static_cast<float>(M_PI);
constexpr float kTwoPi = static_cast<float>(2.0 * M_PI);
constexpr float kNan = std::numeric_limits<float>::quiet_NaN();

// Float modulo with the sign of the divisor (floor semantics), as the reference's `%` on tensors.
float FloorMod(float value, float divisor) {
  const float truncated = std::fmod(value, divisor);
  if (truncated != 0.0f && ((divisor < 0.0f) != (truncated < 0.0f))) return truncated + divisor;
  return truncated;
}

}  // namespace

float WrapAngle(float angle) { return FloorMod(angle + kPi, kTwoPi) - kPi; }

void CentralDifference(std::span<const float> values, float pad, std::vector<float>* out) {
  const size_t n = values.size();
  out->assign(n, pad);
  for (size_t i = 1; i + 1 < n; ++i) (*out)[i] = (values[i + 1] - values[i - 1]) / 2.0f;
}

void CentralLogicalAnd(std::span<const uint8_t> values, std::vector<uint8_t>* out) {
  const size_t n = values.size();
  out->assign(n, 0);
  for (size_t i = 1; i + 1 < n; ++i) {
    (*out)[i] = (values[i - 1] != 0 && values[i + 1] != 0) ? 1 : 0;
  }
}

void ComputeKinematicFeatures(std::span<const float> x, std::span<const float> y,
                              std::span<const float> z, std::span<const float> heading, float dt,
                              KinematicFeatures* out) {
  const size_t n = x.size();
  const float dt_squared = static_cast<float>(static_cast<double>(dt) * static_cast<double>(dt));
  out->linear_speed.assign(n, kNan);
  // angular_speed first holds the per-step heading change (before dividing by dt), which also
  // feeds the angular acceleration.
  std::vector<float>& heading_step = out->angular_speed;
  heading_step.assign(n, kNan);
  for (size_t i = 1; i + 1 < n; ++i) {
    const float dx = (x[i + 1] - x[i - 1]) / 2.0f;
    const float dy = (y[i + 1] - y[i - 1]) / 2.0f;
    const float dz = (z[i + 1] - z[i - 1]) / 2.0f;
    out->linear_speed[i] = std::sqrt(dx * dx + dy * dy + dz * dz) / dt;
    const float dh = (heading[i + 1] - heading[i - 1]) / 2.0f;
    heading_step[i] = WrapAngle(dh * 2.0f) / 2.0f;
  }
  CentralDifference(out->linear_speed, kNan, &out->linear_acceleration);
  for (float& value : out->linear_acceleration) value /= dt;
  out->angular_acceleration.assign(n, kNan);
  for (size_t i = 1; i + 1 < n; ++i) {
    const float d2h = (heading_step[i + 1] - heading_step[i - 1]) / 2.0f;
    out->angular_acceleration[i] = WrapAngle(d2h * 2.0f) / 2.0f / dt_squared;
  }
  for (float& value : heading_step) value /= dt;
}

void ComputeKinematicValidity(std::span<const uint8_t> valid, std::vector<uint8_t>* speed_valid,
                              std::vector<uint8_t>* acceleration_valid) {
  CentralLogicalAnd(valid, speed_valid);
  CentralLogicalAnd(*speed_valid, acceleration_valid);
}

}  // namespace trajbench::metrics
