#include "plugins/baseline_common/polyline.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench::baselines {
namespace {

constexpr double kMergeDistance = 1e-3;

}  // namespace

Polyline::Polyline(const std::vector<Eigen::Vector2d>& points) {
  for (const Eigen::Vector2d& point : points) {
    if (!point.allFinite()) continue;
    if (!points_.empty() && (point - points_.back()).norm() < kMergeDistance) continue;
    cumulative_.push_back(points_.empty() ? 0.0
                                          : cumulative_.back() + (point - points_.back()).norm());
    points_.push_back(point);
  }
}

double Polyline::SegmentHeading(size_t segment) const {
  const Eigen::Vector2d d = points_[segment + 1] - points_[segment];
  return std::atan2(d.y(), d.x());
}

Polyline::Pose Polyline::At(double s) const {
  const size_t last_segment = points_.size() - 2;
  size_t segment = 0;
  if (s >= cumulative_.back()) {
    segment = last_segment;
  } else if (s > 0.0) {
    segment = static_cast<size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) -
                                  cumulative_.begin()) -
              1;
    segment = std::min(segment, last_segment);
  }
  const Eigen::Vector2d start = points_[segment];
  const Eigen::Vector2d delta = points_[segment + 1] - start;
  const double segment_length = cumulative_[segment + 1] - cumulative_[segment];
  const Eigen::Vector2d tangent = delta / segment_length;
  Pose pose;
  pose.position = start + tangent * (s - cumulative_[segment]);
  pose.heading = std::atan2(tangent.y(), tangent.x());
  pose.left = Eigen::Vector2d(-tangent.y(), tangent.x());
  return pose;
}

Polyline::Projection Polyline::Project(const Eigen::Vector2d& point) const {
  Projection best{0.0, 0.0, std::numeric_limits<double>::infinity(), 0.0};
  for (size_t segment = 0; segment + 1 < points_.size(); ++segment) {
    const Eigen::Vector2d start = points_[segment];
    const Eigen::Vector2d delta = points_[segment + 1] - start;
    const double segment_length = cumulative_[segment + 1] - cumulative_[segment];
    const Eigen::Vector2d tangent = delta / segment_length;
    const Eigen::Vector2d offset = point - start;
    const double unclamped = offset.dot(tangent);
    const double along = std::clamp(unclamped, 0.0, segment_length);
    const double distance = (offset - tangent * along).norm();
    if (distance < best.distance) {
      // Before the first point or past the last one, s continues along the end tangent.
      const bool extrapolate = (segment == 0 && unclamped < 0.0) ||
                               (segment + 2 == points_.size() && unclamped > segment_length);
      best.s = cumulative_[segment] + (extrapolate ? unclamped : along);
      best.lateral = tangent.x() * offset.y() - tangent.y() * offset.x();
      best.distance = distance;
      best.heading = std::atan2(tangent.y(), tangent.x());
    }
  }
  return best;
}

}  // namespace trajbench::baselines
