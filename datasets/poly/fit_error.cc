#include "datasets/poly/fit_error.h"

#include <algorithm>
#include <cmath>

namespace trajbench::poly {
namespace {

constexpr double kRestSpeed = 1e-9;

Eigen::Vector2d FallbackDirection(const BernsteinCurve& curve) {
  const ControlPoints& w = curve.control_points();
  const Eigen::Vector2d chord = (w.row(w.rows() - 1) - w.row(0)).transpose();
  if (chord.norm() > kRestSpeed) return chord.normalized();
  return Eigen::Vector2d::UnitX();
}

}  // namespace

FitError ComputeFitError(const BernsteinCurve& curve,
                         const Eigen::Ref<const Eigen::VectorXd>& params,
                         const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2>>& points) {
  FitError error;
  const Eigen::Index count = std::min<Eigen::Index>(params.size(), points.rows());
  if (count == 0) return error;
  const Eigen::Vector2d fallback = FallbackDirection(curve);
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::Vector2d residual = points.row(i).transpose() - curve.Position(params(i));
    const Eigen::Vector2d tangent = curve.Velocity(params(i));
    const Eigen::Vector2d u = tangent.norm() > kRestSpeed ? tangent.normalized() : fallback;
    const double distance = residual.norm();
    error.mean += distance;
    error.longitudinal += std::abs(residual.dot(u));
    error.lateral += std::abs(u.x() * residual.y() - u.y() * residual.x());
    error.max = std::max(error.max, distance);
  }
  error.mean /= count;
  error.longitudinal /= count;
  error.lateral /= count;
  return error;
}

}  // namespace trajbench::poly
