#include "datasets/scene/polyline.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::scene {
namespace {

// The parameter t in [0, 1] of the point of [a, b] nearest to `point`.
double SegmentParameter(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double squared_length = ab.squaredNorm();
  if (squared_length == 0.0) return 0.0;
  return std::clamp((point - a).dot(ab) / squared_length, 0.0, 1.0);
}

double Cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

bool OnSegment(const Eigen::Vector2d& point, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  if (Cross(b - a, point - a) != 0.0) return false;
  return std::min(a.x(), b.x()) <= point.x() && point.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= point.y() && point.y() <= std::max(a.y(), b.y());
}

}  // namespace

double PointToSegmentDistance(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const double t = SegmentParameter(point, a, b);
  return (point - (a + t * (b - a))).norm();
}

Polyline::Polyline(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  cumulative_length_.reserve(points_.size());
  double s = 0.0;
  for (size_t i = 0; i < points_.size(); ++i) {
    if (i > 0) s += (points_[i] - points_[i - 1]).norm();
    cumulative_length_.push_back(s);
  }
}

double Polyline::Length() const {
  return cumulative_length_.empty() ? 0.0 : cumulative_length_.back();
}

absl::StatusOr<Eigen::Vector2d> Polyline::Interpolate(double s) const {
  if (points_.empty()) return absl::InvalidArgumentError("Polyline::Interpolate: empty polyline");
  if (!std::isfinite(s)) {
    return absl::InvalidArgumentError(
        absl::StrCat("Polyline::Interpolate: arc length ", s, " is not finite"));
  }
  const double clamped = std::clamp(s, 0.0, Length());
  // The last point with s_i <= clamped; its segment has positive length unless it is the end.
  const auto after =
      std::upper_bound(cumulative_length_.begin(), cumulative_length_.end(), clamped);
  const size_t i = static_cast<size_t>(after - cumulative_length_.begin()) - 1;
  if (i + 1 >= points_.size()) return points_.back();
  const double t =
      (clamped - cumulative_length_[i]) / (cumulative_length_[i + 1] - cumulative_length_[i]);
  return Eigen::Vector2d(points_[i] + t * (points_[i + 1] - points_[i]));
}

absl::StatusOr<PolylineProjection> Polyline::Project(const Eigen::Vector2d& point) const {
  if (points_.empty()) return absl::InvalidArgumentError("Polyline::Project: empty polyline");
  PolylineProjection best;
  best.point = points_[0];
  best.distance = (point - points_[0]).norm();
  for (size_t i = 0; i + 1 < points_.size(); ++i) {
    const double t = SegmentParameter(point, points_[i], points_[i + 1]);
    const Eigen::Vector2d nearest = points_[i] + t * (points_[i + 1] - points_[i]);
    const double distance = (point - nearest).norm();
    if (i == 0 || distance < best.distance) {
      best.distance = distance;
      best.segment = static_cast<int>(i);
      best.arc_length =
          cumulative_length_[i] + t * (cumulative_length_[i + 1] - cumulative_length_[i]);
      best.point = nearest;
    }
  }
  return best;
}

absl::StatusOr<Polyline> Polyline::Resample(double spacing) const {
  if (points_.empty()) return absl::InvalidArgumentError("Polyline::Resample: empty polyline");
  if (!std::isfinite(spacing) || spacing <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("Polyline::Resample: spacing ", spacing, " must be finite and > 0"));
  }
  constexpr double kRemainderTolerance = 1e-9;
  const double length = Length();
  const double full_steps = std::floor((length + kRemainderTolerance) / spacing);
  if (full_steps + 2.0 > kMaxResampledPoints) {
    return absl::InvalidArgumentError(absl::StrCat("Polyline::Resample: length ", length,
                                                   " at spacing ", spacing, " gives more than ",
                                                   kMaxResampledPoints, " points"));
  }
  const int steps = static_cast<int>(full_steps);
  std::vector<Eigen::Vector2d> resampled;
  resampled.reserve(steps + 2);
  for (int k = 0; k <= steps; ++k) {
    absl::StatusOr<Eigen::Vector2d> point = Interpolate(std::min(k * spacing, length));
    if (!point.ok()) return point.status();
    resampled.push_back(*point);
  }
  if (length - steps * spacing > kRemainderTolerance) resampled.push_back(points_.back());
  return Polyline(std::move(resampled));
}

Polyline PolylineFromXyz(std::span<const Eigen::Vector3d> points) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const Eigen::Vector3d& point : points) xy.push_back(point.head<2>());
  return Polyline(std::move(xy));
}

double SignedArea(std::span<const Eigen::Vector2d> polygon) {
  if (polygon.size() < 3) return 0.0;
  double twice_area = 0.0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    twice_area += Cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * twice_area;
}

bool PointInPolygon(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> polygon) {
  if (polygon.size() < 3) return false;
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& a = polygon[j];
    const Eigen::Vector2d& b = polygon[i];
    if (OnSegment(point, a, b)) return true;
    // Half-open rule on y so that a vertex shared by two edges is counted once.
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x_cross = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (point.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

}  // namespace trajbench::scene
