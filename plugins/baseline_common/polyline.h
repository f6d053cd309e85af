// A 2-D polyline parameterised by arc length s in [0, length()]: pose lookup (extrapolating along
// the end tangents outside that range) and projection of a point. Consecutive points closer than
// 1 mm are merged; a polyline with fewer than two distinct points is empty() and must not be
// queried.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_POLYLINE_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_POLYLINE_H_

#include <Eigen/Core>
#include <vector>

namespace trajbench::baselines {

class Polyline {
 public:
  struct Pose {
    Eigen::Vector2d position;
    double heading;        // tangent direction, radians
    Eigen::Vector2d left;  // unit normal to the left of the tangent
  };
  struct Projection {
    double s;         // arc length of the closest point; < 0 before the start, > length()
                      // past the end (measured along the end tangents)
    double lateral;   // signed distance from the tangent line, positive to the left
    double distance;  // distance to the closest point of the polyline itself
    double heading;   // tangent direction at s
  };

  Polyline() = default;
  explicit Polyline(const std::vector<Eigen::Vector2d>& points);

  bool empty() const { return points_.size() < 2; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  const Eigen::Vector2d& front() const { return points_.front(); }
  const Eigen::Vector2d& back() const { return points_.back(); }
  double StartHeading() const { return SegmentHeading(0); }
  double EndHeading() const { return SegmentHeading(points_.size() - 2); }

  Pose At(double s) const;
  Projection Project(const Eigen::Vector2d& point) const;

 private:
  double SegmentHeading(size_t segment) const;

  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_;  // arc length at each point
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_POLYLINE_H_
