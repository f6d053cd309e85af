// The lane_follow baseline (marginal, joint). Per output agent, independently:
// - candidate lane paths (baseline_common/candidate_paths.h) covering the distance the agent can
//   travel in the horizon at 1.5x its speed profile;
// - one hypothesis per path at the nominal speed profile (baseline_common/path_motion.h: current
//   speed, damped current longitudinal acceleration, speed >= 0), lateral offset decaying to the
//   centreline, heading = path tangent, log weight = the path's plausibility;
// - remaining modes: speed variants (factors 1 -/+ 0.25 k on the initial speed, log weight
//   -0.5 ((f - 1) / 0.25)^2 added) of the paths, best paths first;
// - no path (pedestrians, no lane within reach): constant velocity with the same speed variants.
// Hypotheses are sorted by log weight, the agent's mode probabilities are their softmax.
// A mode of an agent holding any non-finite value (overflow from huge finite inputs) is replaced
// by the agent's last known pose at every step (baseline_common/finite_output.h).
// Joint: scene mode k is the k-th mode of every agent, with probability the mean over agents of
// their k-th mode probability. Config: {"modes": K} (1..16, default 6). Stateless: thread safe.
#ifndef TRAJBENCH_PLUGINS_LANE_FOLLOW_LANE_FOLLOW_PREDICTOR_H_
#define TRAJBENCH_PLUGINS_LANE_FOLLOW_LANE_FOLLOW_PREDICTOR_H_

#include <string>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

class LaneFollowPredictor : public plugin::Predictor {
 public:
  explicit LaneFollowPredictor(const std::string& config_json);

  plugin::Info Describe() const override;
  void Predict(const plugin::Scene& scene, const plugin::Request& request,
               plugin::Output& output) override;

 private:
  int modes_ = 6;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_LANE_FOLLOW_LANE_FOLLOW_PREDICTOR_H_
