#include "server/metrics/waymo_motion/predicted_box_overlap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace trajbench::metrics {
namespace {

double Direction(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

// True when the projections of the two corner sets onto `axis` overlap by a positive length.
bool ProjectionsOverlapStrictly(const std::array<Eigen::Vector2d, 4>& a,
                                const std::array<Eigen::Vector2d, 4>& b,
                                const Eigen::Vector2d& axis) {
  double a_min = a[0].dot(axis);
  double a_max = a_min;
  double b_min = b[0].dot(axis);
  double b_max = b_min;
  for (int i = 1; i < 4; ++i) {
    a_min = std::min(a_min, a[i].dot(axis));
    a_max = std::max(a_max, a[i].dot(axis));
    b_min = std::min(b_min, b[i].dot(axis));
    b_max = std::max(b_max, b[i].dot(axis));
  }
  return a_min < b_max && b_min < a_max;
}

}  // namespace

double PredictedHeading(const std::vector<Eigen::Vector2d>& points, int index) {
  const int n = static_cast<int>(points.size());
  if (n < 2 || index < 0 || index >= n) {
    return 0.0;
  }
  if (index == 0) {
    return Direction(points[0], points[1]);
  }
  if (index == n - 1) {
    return Direction(points[n - 2], points[n - 1]);
  }
  const double incoming = Direction(points[index - 1], points[index]);
  const double outgoing = Direction(points[index], points[index + 1]);
  return std::atan2(std::sin(incoming) + std::sin(outgoing),
                    std::cos(incoming) + std::cos(outgoing));
}

bool BoxesOverlapWithPositiveArea(const scene::OrientedBox& a, const scene::OrientedBox& b) {
  if (!(a.length > 0.0 && a.width > 0.0 && b.length > 0.0 && b.width > 0.0)) {
    return false;
  }
  const std::array<Eigen::Vector2d, 4> a_corners = a.Corners();
  const std::array<Eigen::Vector2d, 4> b_corners = b.Corners();
  const std::array<Eigen::Vector2d, 4> axes = {
      Eigen::Vector2d(std::cos(a.heading), std::sin(a.heading)),
      Eigen::Vector2d(-std::sin(a.heading), std::cos(a.heading)),
      Eigen::Vector2d(std::cos(b.heading), std::sin(b.heading)),
      Eigen::Vector2d(-std::sin(b.heading), std::cos(b.heading))};
  for (const Eigen::Vector2d& axis : axes) {
    if (!ProjectionsOverlapStrictly(a_corners, b_corners, axis)) {
      return false;
    }
  }
  return true;
}

}  // namespace trajbench::metrics
