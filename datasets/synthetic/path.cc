#include "datasets/synthetic/path.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trajbench::synthetic {
namespace {

double WrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace

Path::Path(const Points2& points) {
  for (const Eigen::Vector2d& p : points) {
    if (!points_.empty() && (p - points_.back()).norm() < 1e-9) continue;
    arc_.push_back(points_.empty() ? 0.0 : arc_.back() + (p - points_.back()).norm());
    points_.push_back(p);
  }
}

int Path::SegmentAt(double s) const {
  const int segments = static_cast<int>(points_.size()) - 1;
  if (segments <= 0) return -1;
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const int index = static_cast<int>(it - arc_.begin()) - 1;
  return std::clamp(index, 0, segments - 1);
}

Eigen::Vector2d Path::Direction(int segment) const {
  return (points_[segment + 1] - points_[segment]) / (arc_[segment + 1] - arc_[segment]);
}

Eigen::Vector2d Path::PointAt(double s) const {
  if (points_.empty()) return Eigen::Vector2d::Zero();
  const int segment = SegmentAt(s);
  if (segment < 0) return points_.front();
  return points_[segment] + (s - arc_[segment]) * Direction(segment);
}

double Path::HeadingAt(double s) const {
  const int segment = SegmentAt(s);
  if (segment < 0) return 0.0;
  const Eigen::Vector2d d = Direction(segment);
  return std::atan2(d.y(), d.x());
}

double Path::CurvatureAt(double s) const {
  const int segment = SegmentAt(s);
  const int segments = static_cast<int>(points_.size()) - 1;
  if (segment < 0 || segments < 2) return 0.0;
  const int a = std::max(segment - 1, 0);
  const int b = std::min(segment + 1, segments - 1);
  if (a == b) return 0.0;
  const Eigen::Vector2d da = Direction(a);
  const Eigen::Vector2d db = Direction(b);
  const double turn = WrapAngle(std::atan2(db.y(), db.x()) - std::atan2(da.y(), da.x()));
  const double distance = 0.5 * (arc_[b + 1] + arc_[b]) - 0.5 * (arc_[a + 1] + arc_[a]);
  return distance > 0.0 ? turn / distance : 0.0;
}

Eigen::Vector2d Path::OffsetPointAt(double s, double offset) const {
  const double h = HeadingAt(s);
  return PointAt(s) + offset * Eigen::Vector2d(-std::sin(h), std::cos(h));
}

Points2 Path::Sample(double from, double to, double spacing) const {
  return SampleOffset(from, to, spacing, 0.0);
}

Points2 Path::SampleOffset(double from, double to, double spacing, double offset) const {
  const double length = std::max(to - from, 0.0);
  const int intervals = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
  Points2 out;
  out.reserve(intervals + 1);
  for (int i = 0; i <= intervals; ++i) {
    out.push_back(OffsetPointAt(from + length * i / intervals, offset));
  }
  return out;
}

Path Path::Reversed() const { return Path(Points2(points_.rbegin(), points_.rend())); }

Path Path::Then(const Path& next) const {
  Points2 joined = points_;
  joined.insert(joined.end(), next.points_.begin(), next.points_.end());
  return Path(joined);
}

}  // namespace trajbench::synthetic
