// Displacement errors of one predicted trajectory against the observed future, the building block
// of every accuracy metric (thesis 2.1.3; reference/argoverse2.md section 3).
//
// A trajectory is read through a TrajectoryView: step t has x at values[t * stride] and y at
// values[t * stride + 1] (stride 3 for a Prediction, which interleaves x, y, heading; stride 2 for
// a plain list of points). Errors are 2D Euclidean distances in metres.
//
// Validity follows the truth: the ADE is the mean error over the future steps where the truth is
// valid (absent when none is); the FDE is the error at the LAST future step and is absent when the
// truth is invalid there: we do not fall back to the last valid step, so a final-step metric does
// not apply to an agent whose last step is unobserved. Homogenized marginal targets are valid over
// the whole horizon, so for them both always exist.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_DISPLACEMENT_ERRORS_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_DISPLACEMENT_ERRORS_H_

#include <Eigen/Core>
#include <optional>
#include <span>

#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::metrics {

struct TrajectoryView {
  const double* values = nullptr;
  int num_steps = 0;
  int stride = 2;

  Eigen::Vector2d Position(int step) const {
    const double* p = values + static_cast<std::ptrdiff_t>(step) * stride;
    return Eigen::Vector2d(p[0], p[1]);
  }
};

// The trajectory of prediction slot `agent_slot` (an index into prediction.agents) in `mode`.
// The caller guarantees that the prediction has been validated and the indices are in range.
TrajectoryView ModeTrajectory(const Prediction& prediction, int mode, int agent_slot);

// Error at each step, written to `errors` (size predicted.num_steps); steps where the truth is
// invalid get 0. Requires truth rows and valid rows >= predicted.num_steps.
void StepErrors(const TrajectoryView& predicted, const scene::StepPoints& truth,
                const scene::StepMask& valid, std::span<double> errors);

// Sum of the errors over the valid steps and their number (the parts of a pooled mean).
struct ErrorSum {
  double sum = 0.0;
  int count = 0;
};
ErrorSum ValidErrorSum(const TrajectoryView& predicted, const scene::StepPoints& truth,
                       const scene::StepMask& valid);

// Mean error over the valid steps; absent when no step is valid.
std::optional<double> AverageDisplacementError(const TrajectoryView& predicted,
                                               const scene::StepPoints& truth,
                                               const scene::StepMask& valid);

// Error at the last step; absent when the truth is invalid there (or there is no step).
std::optional<double> FinalDisplacementError(const TrajectoryView& predicted,
                                             const scene::StepPoints& truth,
                                             const scene::StepMask& valid);

// The Brier-weighted error of A2: error + (1 - probability)^2.
double BrierError(double error, double probability);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_DISPLACEMENT_ERRORS_H_
