#include "datasets/poly/bernstein_curve.h"

#include <cmath>
#include <utility>

#include "datasets/poly/bernstein.h"

namespace trajbench::poly {

BernsteinCurve::BernsteinCurve(ControlPoints control_points, double s0, double s1)
    : control_points_(std::move(control_points)), s0_(s0), s1_(s1) {}

Eigen::Vector2d BernsteinCurve::Evaluate(double s, int order) const {
  const Eigen::VectorXd basis = BernsteinBasisDerivative(degree(), Tau(s), order);
  return control_points_.transpose() * basis / std::pow(duration(), order);
}

BernsteinCurve BernsteinCurve::Elevated() const {
  return BernsteinCurve(DegreeElevation(degree()) * control_points_, s0_, s1_);
}

}  // namespace trajbench::poly
