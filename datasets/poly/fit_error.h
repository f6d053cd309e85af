// Average fit error (AFE, thesis 3.3) of a curve against its samples, and its split into the
// longitudinal and lateral directions of motion (thesis 3.6.1).
#ifndef TRAJBENCH_DATASETS_POLY_FIT_ERROR_H_
#define TRAJBENCH_DATASETS_POLY_FIT_ERROR_H_

#include <Eigen/Core>

#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {

struct FitError {
  double mean = 0.0;          // mean Euclidean distance [m]
  double longitudinal = 0.0;  // mean |error . u|, u the unit tangent of the curve [m]
  double lateral = 0.0;       // mean |error x u| [m]
  double max = 0.0;           // largest Euclidean distance [m]
};

// Errors between curve(params[i]) and points.row(i); params are in the curve's own parameter
// (seconds for trajectories, metres for map elements). The tangent u is the curve's derivative at
// the sample; where the curve is momentarily at rest (|c'| < 1e-9 per unit parameter) the direction
// from the first to the last control point is used, and the +x axis if the curve does not move at
// all. Empty input gives all zeros.
FitError ComputeFitError(const BernsteinCurve& curve,
                         const Eigen::Ref<const Eigen::VectorXd>& params,
                         const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 2>>& points);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_FIT_ERROR_H_
