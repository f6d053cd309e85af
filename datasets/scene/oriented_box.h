// An object's bounding box in the ground plane: centre, heading (direction of the length axis,
// radians counter-clockwise from +x), length along the heading, width across it, and height (kept
// for the 3-D metrics; every function here is 2-D and ignores it). Sizes in metres, >= 0.
// Boundaries are closed: touching boxes overlap and have distance 0.
#ifndef TRAJBENCH_DATASETS_SCENE_ORIENTED_BOX_H_
#define TRAJBENCH_DATASETS_SCENE_ORIENTED_BOX_H_

#include <Eigen/Core>
#include <array>

namespace trajbench::scene {

struct OrientedBox {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double heading = 0.0;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;

  // Counter-clockwise: front-right, front-left, rear-left, rear-right, where front is +length/2
  // along the heading and left is +width/2 to its left.
  std::array<Eigen::Vector2d, 4> Corners() const;

  // True when `point` lies inside or on the boundary.
  bool Contains(const Eigen::Vector2d& point) const;
};

// Separating-axis test over the four edge normals of the two boxes.
bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b);

// Smallest Euclidean distance between the two boxes; 0 when they overlap.
double BoxDistance(const OrientedBox& a, const OrientedBox& b);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_ORIENTED_BOX_H_
