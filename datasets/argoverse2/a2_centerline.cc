#include "datasets/argoverse2/a2_centerline.h"

#include <algorithm>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

// Every point of `many` averaged with `single`.
scene::MapPoints AverageWithPoint(const Eigen::Vector3d& single, const scene::MapPoints& many) {
  scene::MapPoints mid;
  mid.reserve(many.size());
  for (const Eigen::Vector3d& point : many) mid.push_back(0.5 * (single + point));
  return mid;
}

}  // namespace

absl::StatusOr<scene::MapPoints> ResampleByArcLength(const scene::MapPoints& points,
                                                     int num_points) {
  if (points.empty()) return absl::InvalidArgumentError("cannot resample an empty polyline");
  if (num_points < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("cannot resample to ", num_points, " points (need at least 2)"));
  }
  std::vector<double> cumulative(points.size(), 0.0);
  for (size_t i = 1; i < points.size(); ++i) {
    cumulative[i] = cumulative[i - 1] + (points[i] - points[i - 1]).norm();
  }
  const double total = cumulative.back();
  scene::MapPoints resampled;
  resampled.reserve(num_points);
  if (!(total > 0.0)) {
    resampled.assign(num_points, points.front());
    return resampled;
  }
  size_t segment = 0;
  for (int k = 0; k < num_points; ++k) {
    const double s = total * k / (num_points - 1);
    while (segment + 2 < points.size() && cumulative[segment + 1] < s) ++segment;
    const double start = cumulative[segment];
    const double length = cumulative[segment + 1] - start;
    const double fraction = length > 0.0 ? std::clamp((s - start) / length, 0.0, 1.0) : 0.0;
    resampled.push_back(points[segment] + fraction * (points[segment + 1] - points[segment]));
  }
  resampled.back() = points.back();
  return resampled;
}

absl::StatusOr<scene::MapPoints> A2CenterlineFromBoundaries(const scene::MapPoints& left,
                                                            const scene::MapPoints& right) {
  if (left.empty() || right.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "cannot derive a centerline: the ", left.empty() ? "left" : "right", " boundary is empty"));
  }
  if (left.size() == 1) return AverageWithPoint(left.front(), right);
  if (right.size() == 1) return AverageWithPoint(right.front(), left);
  TRAJBENCH_ASSIGN_OR_RETURN(scene::MapPoints left_resampled,
                             ResampleByArcLength(left, kA2CenterlinePoints));
  TRAJBENCH_ASSIGN_OR_RETURN(scene::MapPoints right_resampled,
                             ResampleByArcLength(right, kA2CenterlinePoints));
  scene::MapPoints mid(kA2CenterlinePoints);
  for (int i = 0; i < kA2CenterlinePoints; ++i) {
    mid[i] = 0.5 * (left_resampled[i] + right_resampled[i]);
  }
  return mid;
}

}  // namespace trajbench::argoverse2
