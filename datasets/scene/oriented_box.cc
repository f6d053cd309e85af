#include "datasets/scene/oriented_box.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "datasets/scene/polyline.h"

namespace trajbench::scene {
namespace {

Eigen::Vector2d LengthAxis(const OrientedBox& box) {
  return Eigen::Vector2d(std::cos(box.heading), std::sin(box.heading));
}

Eigen::Vector2d WidthAxis(const OrientedBox& box) {
  return Eigen::Vector2d(-std::sin(box.heading), std::cos(box.heading));
}

// Half the extent of `box` projected onto the unit vector `axis`.
double ProjectedRadius(const OrientedBox& box, const Eigen::Vector2d& axis) {
  return 0.5 * box.length * std::abs(axis.dot(LengthAxis(box))) +
         0.5 * box.width * std::abs(axis.dot(WidthAxis(box)));
}

// Smallest distance from a corner of `from` to an edge of `to`.
double CornerToEdgeDistance(const OrientedBox& from, const OrientedBox& to) {
  const std::array<Eigen::Vector2d, 4> corners = from.Corners();
  const std::array<Eigen::Vector2d, 4> edges = to.Corners();
  double distance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& corner : corners) {
    for (size_t i = 0; i < edges.size(); ++i) {
      distance = std::min(distance,
                          PointToSegmentDistance(corner, edges[i], edges[(i + 1) % edges.size()]));
    }
  }
  return distance;
}

}  // namespace

std::array<Eigen::Vector2d, 4> OrientedBox::Corners() const {
  const Eigen::Vector2d front = 0.5 * length * LengthAxis(*this);
  const Eigen::Vector2d left = 0.5 * width * WidthAxis(*this);
  return {center + front - left, center + front + left, center - front + left,
          center - front - left};
}

bool OrientedBox::Contains(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d offset = point - center;
  return std::abs(offset.dot(LengthAxis(*this))) <= 0.5 * length &&
         std::abs(offset.dot(WidthAxis(*this))) <= 0.5 * width;
}

bool BoxesOverlap(const OrientedBox& a, const OrientedBox& b) {
  const Eigen::Vector2d offset = b.center - a.center;
  for (const Eigen::Vector2d& axis : {LengthAxis(a), WidthAxis(a), LengthAxis(b), WidthAxis(b)}) {
    if (std::abs(offset.dot(axis)) > ProjectedRadius(a, axis) + ProjectedRadius(b, axis)) {
      return false;
    }
  }
  return true;
}

double BoxDistance(const OrientedBox& a, const OrientedBox& b) {
  if (BoxesOverlap(a, b)) return 0.0;
  // For disjoint convex polygons the nearest pair always involves a vertex of one of them.
  return std::min(CornerToEdgeDistance(a, b), CornerToEdgeDistance(b, a));
}

}  // namespace trajbench::scene
