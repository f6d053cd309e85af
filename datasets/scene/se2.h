// Rigid 2-D transforms (SE(2)): p' = R(angle) p + translation, angles in radians counter-clockwise.
//
// An Se2 maps coordinates of a source frame into a target frame. Composition reads right to left:
// (a * b).ApplyToPoint(p) == a.ApplyToPoint(b.ApplyToPoint(p)). FromPose(x, y, heading) is the
// transform "local frame of an object at that pose -> world": the object's own origin maps to
// (x, y) and its +x axis to the direction `heading`; its Inverse() maps world into the local frame.
// The stored angle is always wrapped to (-pi, pi].
#ifndef TRAJBENCH_DATASETS_SCENE_SE2_H_
#define TRAJBENCH_DATASETS_SCENE_SE2_H_

#include <Eigen/Core>

namespace trajbench::scene {

// The angle congruent to `angle` modulo 2 pi in (-pi, pi]; NaN for a non-finite input.
double WrapAngle(double angle);

class Se2 {
 public:
  // The identity.
  Se2() = default;
  Se2(double angle, const Eigen::Vector2d& translation);

  static Se2 FromPose(double x, double y, double heading);

  double angle() const { return angle_; }
  const Eigen::Vector2d& translation() const { return translation_; }
  Eigen::Matrix2d Rotation() const;

  // a * b: first b, then a.
  Se2 operator*(const Se2& other) const;
  Se2 Inverse() const;

  // R p + t.
  Eigen::Vector2d ApplyToPoint(const Eigen::Vector2d& point) const;
  // R d (velocities, unit directions, offsets: no translation).
  Eigen::Vector2d ApplyToDirection(const Eigen::Vector2d& direction) const;
  // WrapAngle(heading + angle).
  double ApplyToHeading(double heading) const;

 private:
  double angle_ = 0.0;
  double cos_ = 1.0;
  double sin_ = 0.0;
  Eigen::Vector2d translation_ = Eigen::Vector2d::Zero();
};

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_SE2_H_
