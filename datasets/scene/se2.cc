#include "datasets/scene/se2.h"

#include <cmath>
#include <numbers>

namespace trajbench::scene {

double WrapAngle(double angle) {
  // std::remainder gives [-pi, pi] exactly (relative to the double 2 pi); move -pi to +pi.
  const double wrapped = std::remainder(angle, 2.0 * std::numbers::pi);
  return wrapped <= -std::numbers::pi ? wrapped + 2.0 * std::numbers::pi : wrapped;
}

Se2::Se2(double angle, const Eigen::Vector2d& translation)
    : angle_(WrapAngle(angle)),
      cos_(std::cos(angle)),
      sin_(std::sin(angle)),
      translation_(translation) {}

Se2 Se2::FromPose(double x, double y, double heading) {
  return Se2(heading, Eigen::Vector2d(x, y));
}

Eigen::Matrix2d Se2::Rotation() const {
  Eigen::Matrix2d rotation;
  rotation << cos_, -sin_, sin_, cos_;
  return rotation;
}

Se2 Se2::operator*(const Se2& other) const {
  return Se2(angle_ + other.angle_, ApplyToPoint(other.translation_));
}

Se2 Se2::Inverse() const {
  // (R, t)^-1 = (R^T, -R^T t).
  const Eigen::Vector2d inverse_translation(-(cos_ * translation_.x() + sin_ * translation_.y()),
                                            -(-sin_ * translation_.x() + cos_ * translation_.y()));
  return Se2(-angle_, inverse_translation);
}

Eigen::Vector2d Se2::ApplyToPoint(const Eigen::Vector2d& point) const {
  return ApplyToDirection(point) + translation_;
}

Eigen::Vector2d Se2::ApplyToDirection(const Eigen::Vector2d& direction) const {
  return Eigen::Vector2d(cos_ * direction.x() - sin_ * direction.y(),
                         sin_ * direction.x() + cos_ * direction.y());
}

double Se2::ApplyToHeading(double heading) const { return WrapAngle(heading + angle_); }

}  // namespace trajbench::scene
