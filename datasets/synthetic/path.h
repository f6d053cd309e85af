// Path: a planar polyline parameterised by arc length, the geometry shared by the road network
// (lane centerlines, boundaries, crosswalks) and the traffic model (routes). Queries beyond either
// end extrapolate along the first / last segment, so an agent driving off the mapped road keeps
// going straight. A path of fewer than two distinct points has length 0 and a heading of 0.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_PATH_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_PATH_H_

#include <Eigen/Core>
#include <vector>

namespace trajbench::synthetic {

using Points2 = std::vector<Eigen::Vector2d>;

class Path {
 public:
  Path() = default;
  // Consecutive points closer than 1e-9 m are merged.
  explicit Path(const Points2& points);

  double Length() const { return arc_.empty() ? 0.0 : arc_.back(); }
  const Points2& points() const { return points_; }

  Eigen::Vector2d PointAt(double s) const;
  // Direction of travel at s [rad].
  double HeadingAt(double s) const;
  // Signed curvature at s (positive turning left) [1/m], from the heading change between the
  // neighbouring segments.
  double CurvatureAt(double s) const;
  // The point at s shifted by `offset` to the left of the direction of travel.
  Eigen::Vector2d OffsetPointAt(double s, double offset) const;

  // Points at arc lengths [from, to] with spacing at most `spacing` (both ends included, at least
  // two points).
  Points2 Sample(double from, double to, double spacing) const;
  // The same, shifted by `offset` to the left.
  Points2 SampleOffset(double from, double to, double spacing, double offset) const;

  Path Reversed() const;
  // This path followed by `next` (a first point of `next` equal to the last point here is merged).
  Path Then(const Path& next) const;

 private:
  int SegmentAt(double s) const;
  Eigen::Vector2d Direction(int segment) const;

  Points2 points_;
  std::vector<double> arc_;
};

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_PATH_H_
