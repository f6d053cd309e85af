#include "datasets/poly/prediction_polynomial.h"

#include <Eigen/QR>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"

namespace trajbench::poly {
namespace {

bool Finite(const KinematicState& state) {
  return state.position.allFinite() && state.velocity.allFinite() && state.acceleration.allFinite();
}

}  // namespace

absl::StatusOr<BernsteinCurve> PredictionCurve(const PredictionAnchors& anchors) {
  if (!std::isfinite(anchors.horizon) || !(anchors.horizon > 0) || !std::isfinite(anchors.t0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("prediction horizon ", anchors.horizon, " s must be positive"));
  }
  if (!(anchors.middle_fraction > 0 && anchors.middle_fraction < 1)) {
    return absl::InvalidArgumentError(
        absl::StrCat("middle anchor at tau ", anchors.middle_fraction, " is not inside (0, 1)"));
  }
  if (!anchors.tracked_position.allFinite() || !Finite(anchors.middle) || !Finite(anchors.end)) {
    return absl::InvalidArgumentError("non-finite tracked or predicted state");
  }
  constexpr int kRows = 7;
  const double h = anchors.horizon;
  Eigen::Matrix<double, kRows, kPredictionDegree + 1> system;
  Eigen::Matrix<double, kRows, 2> targets;
  int row = 0;
  auto add = [&](double tau, int order, const Eigen::Vector2d& value) {
    system.row(row) =
        BernsteinBasisDerivative(kPredictionDegree, tau, order).transpose() / std::pow(h, order);
    targets.row(row) = value.transpose();
    ++row;
  };
  add(0.0, 0, anchors.tracked_position);
  for (const auto& [tau, state] :
       {std::pair{anchors.middle_fraction, anchors.middle}, std::pair{1.0, anchors.end}}) {
    add(tau, 0, state.position);
    add(tau, 1, state.velocity);
    add(tau, 2, state.acceleration);
  }
  ControlPoints control_points = system.colPivHouseholderQr().solve(targets);
  return BernsteinCurve(std::move(control_points), anchors.t0, anchors.t0 + h);
}

}  // namespace trajbench::poly
