// The poly_kalman baseline (marginal, joint). Per output agent:
// - State at the end s1 of the tracked degree-5 history polynomial (position, velocity,
//   acceleration from the Bernstein derivatives); without a usable curve (absent, s1 - s0 < 1 ms,
//   non-finite control points, or a non-finite derived position, velocity, acceleration, speed,
//   yaw rate) the last valid step of the view with zero acceleration and yaw rate (constant
//   velocity, baseline_common/agent_state.h).
// - Speed v0 = |velocity|, heading = its direction (the view's heading below 0.5 m/s), yaw rate
//   = cross(v, a) / |v|^2 clamped to +-kMaxYawRate (0 below 0.5 m/s), longitudinal acceleration
//   = a . heading direction.
// - Extrapolation with constant turn rate and acceleration, both damped: speed as in
//   baseline_common/path_motion.h (acceleration decays with T = 2 s, speed >= 0), yaw rate
//   w(t) = w0 exp(-t / kYawRateTimeConstant); positions by midpoint integration, kSubsteps per
//   output step. Heading output = the integrated heading.
// - Mode k perturbs v0 by u_k speed_sigma and w0 by w_k yaw_rate_sigma, (u, w) taken in the order
//   (0,0) (1,0) (-1,0) (0,1) (0,-1) (1,1) (1,-1) (-1,1) (-1,-1) (2,0) (-2,0) (0,2) (0,-2); the
//   probability of mode k is exp(-(u_k^2 + w_k^2) / 2), normalised over the modes written.
// Joint: scene mode k is perturbation k for every agent (same probabilities).
// A mode of an agent holding any non-finite value (overflow from huge finite inputs) is replaced
// by the initial position and heading at every step (baseline_common/finite_output.h).
// Config: {"modes": K (1..13, default 6), "speed_sigma": m/s (default 1.0),
// "yaw_rate_sigma": rad/s (default 0.1)}. Stateless: thread safe.
#ifndef TRAJBENCH_PLUGINS_POLY_KALMAN_POLY_KALMAN_PREDICTOR_H_
#define TRAJBENCH_PLUGINS_POLY_KALMAN_POLY_KALMAN_PREDICTOR_H_

#include <string>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

class PolyKalmanPredictor : public plugin::Predictor {
 public:
  explicit PolyKalmanPredictor(const std::string& config_json);

  plugin::Info Describe() const override;
  void Predict(const plugin::Scene& scene, const plugin::Request& request,
               plugin::Output& output) override;

 private:
  int modes_ = 6;
  double speed_sigma_ = 1.0;
  double yaw_rate_sigma_ = 0.1;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_POLY_KALMAN_POLY_KALMAN_PREDICTOR_H_
