// AIC and BIC of an empirical Bayes estimate with the thesis' definitions (eq. "AIC"): both are
// maximised, and the log-likelihood enters per trajectory:
//   AIC = log p(Z) / A - dof,  BIC = log p(Z) / A - dof / 2 log(T),
//   dof = dof(theta) + Nd (Nd + 1) / 2, d = 2, dof(theta) = 2 (ego) or 5 (polar).
#ifndef TRAJBENCH_DATASETS_ANALYSIS_INFORMATION_CRITERIA_H_
#define TRAJBENCH_DATASETS_ANALYSIS_INFORMATION_CRITERIA_H_

#include "datasets/analysis/analysis_trajectory.h"
#include "datasets/analysis/empirical_bayes.h"

namespace trajbench::analysis {

int DegreesOfFreedom(int degree, NoiseModelKind kind);

double Aic(const EmpiricalBayesEstimate& estimate);
double Bic(const EmpiricalBayesEstimate& estimate);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_INFORMATION_CRITERIA_H_
