// A 2-D Bernstein curve over a parameter interval [s0, s1] (time in seconds for trajectories,
// arc length in metres for map elements). tau = (s - s0) / (s1 - s0), and derivatives with respect
// to s carry the chain-rule factor 1 / (s1 - s0) per order.
#ifndef TRAJBENCH_DATASETS_POLY_BERNSTEIN_CURVE_H_
#define TRAJBENCH_DATASETS_POLY_BERNSTEIN_CURVE_H_

#include <Eigen/Core>

namespace trajbench::poly {

// Control points, one row per point: (degree + 1) x 2.
using ControlPoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;

class BernsteinCurve {
 public:
  BernsteinCurve() = default;
  // Requires s1 > s0 and at least one control point.
  BernsteinCurve(ControlPoints control_points, double s0, double s1);

  int degree() const { return static_cast<int>(control_points_.rows()) - 1; }
  double s0() const { return s0_; }
  double s1() const { return s1_; }
  double duration() const { return s1_ - s0_; }
  const ControlPoints& control_points() const { return control_points_; }

  double Tau(double s) const { return (s - s0_) / (s1_ - s0_); }

  // The order-th derivative with respect to s at parameter s (order 0: position).
  Eigen::Vector2d Evaluate(double s, int order = 0) const;
  Eigen::Vector2d Position(double s) const { return Evaluate(s, 0); }
  Eigen::Vector2d Velocity(double s) const { return Evaluate(s, 1); }
  Eigen::Vector2d Acceleration(double s) const { return Evaluate(s, 2); }

  // The same curve at degree + 1 (exact degree elevation).
  BernsteinCurve Elevated() const;

 private:
  ControlPoints control_points_ = ControlPoints::Zero(1, 2);
  double s0_ = 0.0;
  double s1_ = 1.0;
};

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_BERNSTEIN_CURVE_H_
