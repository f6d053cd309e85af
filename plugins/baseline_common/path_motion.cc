#include "plugins/baseline_common/path_motion.h"

#include <algorithm>
#include <cmath>

namespace trajbench::baselines {
namespace {

double ClampedAcceleration(double a0) {
  return std::isfinite(a0) ? std::clamp(a0, kMinAcceleration, kMaxAcceleration) : 0.0;
}

// Unclamped distance v0 tau + a0 T (tau - T (1 - exp(-tau / T))).
double Unclamped(double v0, double a0, double tau) {
  const double t = kAccelerationTimeConstant;
  return v0 * tau + a0 * t * (tau - t * (1.0 - std::exp(-tau / t)));
}

}  // namespace

double DampedSpeed(double v0, double a0, double elapsed) {
  const double a = ClampedAcceleration(a0);
  const double t = kAccelerationTimeConstant;
  return std::max(0.0, std::max(v0, 0.0) + a * t * (1.0 - std::exp(-std::max(elapsed, 0.0) / t)));
}

double DampedTravel(double v0, double a0, double elapsed) {
  const double v = std::max(v0, 0.0);
  const double a = ClampedAcceleration(a0);
  const double tau = std::max(elapsed, 0.0);
  const double t = kAccelerationTimeConstant;
  // With a < 0 the speed reaches 0 at tau* = -T ln(1 + v / (a T)) when v + a T <= 0.
  if (a < 0.0 && v + a * t <= 0.0) {
    const double stop_time = -t * std::log1p(v / (a * t));
    return Unclamped(v, a, std::min(tau, stop_time));
  }
  return Unclamped(v, a, tau);
}

double DecayedLateral(double lateral, double elapsed) {
  return lateral * std::exp(-std::max(elapsed, 0.0) / kLateralTimeConstant);
}

PathPose PoseOnPath(const CandidatePath& path, double travelled, double lateral) {
  const Polyline::Pose pose = path.path.At(path.start_s + travelled);
  const Eigen::Vector2d position = pose.position + lateral * pose.left;
  return {position.x(), position.y(), pose.heading};
}

}  // namespace trajbench::baselines
