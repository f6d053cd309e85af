// The observation covariance R of the control-point tracker (thesis 4.4.1): position noise from the
// empirical-Bayes models (ego or polar non-ego, observation_noise.h) and velocity noise given as
// longitudinal / lateral standard deviations in the agent's heading frame. As in the thesis' public
// code, the position noise of the final (current) step is divided by a factor (9 by default) so
// that the tracked curve ends close to the last observation.
#ifndef TRAJBENCH_DATASETS_POLY_TRACKING_NOISE_H_
#define TRAJBENCH_DATASETS_POLY_TRACKING_NOISE_H_

#include <Eigen/Core>

#include "datasets/poly/observation_noise.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::poly {

struct TrackingNoiseModel {
  bool is_ego = true;
  EgoNoise ego;                              // used when is_ego
  PolarNoise non_ego;                        // used otherwise
  double velocity_sigma_longitudinal = 3.0;  // [m/s]
  double velocity_sigma_lateral = 3.0;       // [m/s]
  double final_step_position_divisor = 9.0;

  // Thesis defaults: ego -> ThesisEgoNoise and velocity sigmas (0.5, 0.1) m/s; other agents ->
  // ThesisNonEgoNoise(dataset, type) and velocity sigmas (3, 3) m/s.
  static TrackingNoiseModel ForAgent(scene::DatasetId dataset, scene::AgentType type, bool is_ego);

  // Isotropic position noise sigma_position [m] and velocity noise sigma_velocity [m/s], for data
  // without an ego pose (e.g. a CSV trajectory).
  static TrackingNoiseModel Isotropic(double sigma_position, double sigma_velocity);

  // R for the observation (px, py, vx, vy) of an agent at `position` with `heading`, seen from the
  // ego pose (ignored for ego and isotropic models); final_step applies the divisor.
  Eigen::Matrix4d Covariance(const Eigen::Vector2d& position, double heading,
                             const Eigen::Vector2d& ego_position, double ego_heading,
                             bool final_step) const;
};

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_TRACKING_NOISE_H_
