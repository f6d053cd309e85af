// Average fit error (thesis 3.3, eq. "AFE") of the posterior-mean curves of an empirical Bayes
// estimate, and its longitudinal / lateral split (thesis 3.6.1).
//
// The posterior mean of [omega; e] (type2_likelihood.h) gives the curve w_0 = z_0 - e,
// w_n = w_0 + omega_n; its errors against every observed sample (the first included) are
// measured with poly::ComputeFitError. mean / longitudinal / lateral average over all samples of
// all trajectories (1 / (A T) sum sum, as the thesis); p999 is the 99.9 % percentile of the
// per-trajectory mean errors (the whisker of the thesis' box plots), by linear interpolation.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_POSTERIOR_FIT_ERROR_H_
#define TRAJBENCH_DATASETS_ANALYSIS_POSTERIOR_FIT_ERROR_H_

#include <optional>
#include <span>
#include <vector>

#include "datasets/analysis/type2_likelihood.h"
#include "datasets/analysis/type2_parameters.h"
#include "datasets/poly/bernstein_curve.h"

namespace trajbench::analysis {

struct FitErrorSummary {
  double mean = 0.0;          // m
  double longitudinal = 0.0;  // m
  double lateral = 0.0;       // m
  double p999 = 0.0;          // m
  int trajectories = 0;
};

// The posterior-mean curve of one trajectory (global frame, parameter = time in s). Trajectories
// whose likelihood is not finite under the model give nullopt.
std::optional<poly::BernsteinCurve> PosteriorCurve(Type2Model& model,
                                                   const PreparedTrajectory& trajectory);

FitErrorSummary PosteriorFitError(const Type2Parameters& parameters,
                                  std::span<const PreparedTrajectory> trajectories);

// Linear-interpolation percentile (q in [0, 1]) of values; 0 for an empty set.
double Percentile(std::vector<double> values, double q);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_POSTERIOR_FIT_ERROR_H_
