#include "datasets/synthetic/map_frame.h"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace trajbench::synthetic {

Eigen::Vector2d MapFrame::ToMap(const Eigen::Vector2d& local) const {
  return Eigen::Rotation2Dd(rotation) * local + translation;
}

Eigen::Vector3d MapFrame::ToMapOnGround(const Eigen::Vector2d& local) const {
  const Eigen::Vector2d p = ToMap(local);
  return {p.x(), p.y(), GroundZ(local)};
}

double MapFrame::GroundZ(const Eigen::Vector2d& local) const {
  return ground_z + ground_slope.dot(local);
}

double MapFrame::HeadingToMap(double local_heading) const {
  return std::remainder(local_heading + rotation, 2.0 * std::numbers::pi);
}

}  // namespace trajbench::synthetic
