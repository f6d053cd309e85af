#include "datasets/poly/tracking_noise.h"

#include <Eigen/Geometry>

namespace trajbench::poly {

TrackingNoiseModel TrackingNoiseModel::ForAgent(scene::DatasetId dataset, scene::AgentType type,
                                                bool is_ego) {
  TrackingNoiseModel model;
  model.is_ego = is_ego;
  if (is_ego) {
    model.ego = ThesisEgoNoise(dataset);
    model.velocity_sigma_longitudinal = 0.5;
    model.velocity_sigma_lateral = 0.1;
  } else {
    model.non_ego = ThesisNonEgoNoise(dataset, type);
  }
  return model;
}

TrackingNoiseModel TrackingNoiseModel::Isotropic(double sigma_position, double sigma_velocity) {
  TrackingNoiseModel model;
  model.is_ego = true;
  model.ego = EgoNoise{sigma_position, 0.0};
  model.velocity_sigma_longitudinal = sigma_velocity;
  model.velocity_sigma_lateral = sigma_velocity;
  return model;
}

Eigen::Matrix4d TrackingNoiseModel::Covariance(const Eigen::Vector2d& position, double heading,
                                               const Eigen::Vector2d& ego_position,
                                               double ego_heading, bool final_step) const {
  Eigen::Matrix4d r = Eigen::Matrix4d::Zero();
  Eigen::Matrix2d position_covariance =
      is_ego ? EgoPositionCovariance(ego)
             : NonEgoPositionCovariance(non_ego, position, ego_position, ego_heading);
  if (final_step) position_covariance /= final_step_position_divisor;
  r.topLeftCorner<2, 2>() = position_covariance;
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(heading).toRotationMatrix();
  const Eigen::Vector2d variances(velocity_sigma_longitudinal * velocity_sigma_longitudinal,
                                  velocity_sigma_lateral * velocity_sigma_lateral);
  r.bottomRightCorner<2, 2>() = rotation * variances.asDiagonal() * rotation.transpose();
  return r;
}

}  // namespace trajbench::poly
