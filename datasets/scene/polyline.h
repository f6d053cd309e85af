// 2-D polylines (lane centerlines, road edges, crosswalk centre lines) and polygon helpers for
// closed outlines (crosswalks, drivable areas). Coordinates in metres.
//
// A Polyline is an ordered list of points p_0 .. p_{n-1}; segment i joins p_i and p_{i+1}. Arc
// length s runs from 0 at p_0 to Length() at p_{n-1}. Points are expected to be finite; repeated
// points (zero-length segments) are allowed. A polygon is a vertex list in either orientation, the
// first vertex not repeated at the end (a repeated one adds a zero-length edge and changes
// nothing).
#ifndef TRAJBENCH_DATASETS_SCENE_POLYLINE_H_
#define TRAJBENCH_DATASETS_SCENE_POLYLINE_H_

#include <Eigen/Core>
#include <span>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::scene {

// Euclidean distance from `point` to the closed segment [a, b] (to a when a == b).
double PointToSegmentDistance(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b);

// The nearest point of a polyline to a query point.
struct PolylineProjection {
  double distance = 0.0;    // |query - point|
  int segment = 0;          // segment holding the nearest point (0 if n == 1)
  double arc_length = 0.0;  // s of the nearest point
  Eigen::Vector2d point = Eigen::Vector2d::Zero();  // the nearest point itself
};

class Polyline {
 public:
  Polyline() = default;
  explicit Polyline(std::vector<Eigen::Vector2d> points);

  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  int size() const { return static_cast<int>(points_.size()); }
  bool empty() const { return points_.empty(); }

  // s_i of every point: s_0 = 0, s_{i+1} = s_i + |p_{i+1} - p_i|; one entry per point.
  const std::vector<double>& cumulative_length() const { return cumulative_length_; }
  // s of the last point; 0 for an empty or one-point polyline.
  double Length() const;

  // The point at arc length s (s is clamped to [0, Length()]). Fails on an empty polyline or a
  // non-finite s.
  absl::StatusOr<Eigen::Vector2d> Interpolate(double s) const;

  // The nearest point to `point`; ties go to the lowest segment index. Fails on an empty polyline.
  absl::StatusOr<PolylineProjection> Project(const Eigen::Vector2d& point) const;

  // Points at s = 0, spacing, 2 spacing, ... up to Length(), plus the end point when Length() is
  // not a multiple of spacing (a remainder below 1e-9 m is treated as none), so both end points
  // are kept and every gap but the last has arc length `spacing`. A one-point polyline resamples to
  // itself. Fails on an empty polyline, a spacing that is not finite and > 0, or more than
  // kMaxResampledPoints points.
  absl::StatusOr<Polyline> Resample(double spacing) const;

  static constexpr int kMaxResampledPoints = 10'000'000;

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_length_;
};

// The x, y of 3-D map points (z dropped).
Polyline PolylineFromXyz(std::span<const Eigen::Vector3d> points);

// Shoelace area: positive for a counter-clockwise polygon, negative for clockwise, 0 for fewer
// than three vertices.
double SignedArea(std::span<const Eigen::Vector2d> polygon);

// Even-odd rule, so it also holds for non-convex polygons of either orientation. A point exactly on
// an edge (in floating point) counts as inside. False for fewer than three vertices.
bool PointInPolygon(const Eigen::Vector2d& point, std::span<const Eigen::Vector2d> polygon);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_POLYLINE_H_
