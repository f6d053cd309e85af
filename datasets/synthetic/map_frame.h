// MapFrame: where a synthetic scene's local frame (junction centre at the origin) lies in the
// dataset's map frame (a rotation, then a translation), and the ground elevation there (a plane).
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_MAP_FRAME_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_MAP_FRAME_H_

#include <Eigen/Core>

namespace trajbench::synthetic {

struct MapFrame {
  double rotation = 0.0;  // [rad]
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  double ground_z = 0.0;                                   // elevation at the local origin [m]
  Eigen::Vector2d ground_slope = Eigen::Vector2d::Zero();  // d z / d local (x, y)

  Eigen::Vector2d ToMap(const Eigen::Vector2d& local) const;
  // Map-frame position with the ground elevation as z.
  Eigen::Vector3d ToMapOnGround(const Eigen::Vector2d& local) const;
  double GroundZ(const Eigen::Vector2d& local) const;
  // Local direction (heading or velocity angle) in the map frame.
  double HeadingToMap(double local_heading) const;
};

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_MAP_FRAME_H_
