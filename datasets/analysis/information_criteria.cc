#include "datasets/analysis/information_criteria.h"

#include <cmath>

#include "datasets/analysis/type2_parameters.h"

namespace trajbench::analysis {

int DegreesOfFreedom(int degree, NoiseModelKind kind) {
  return PriorParameterCount(degree) + NoiseParameterCount(kind);
}

double Aic(const EmpiricalBayesEstimate& estimate) {
  return estimate.log_likelihood / estimate.trajectories -
         DegreesOfFreedom(estimate.parameters.degree, estimate.parameters.kind);
}

double Bic(const EmpiricalBayesEstimate& estimate) {
  return estimate.log_likelihood / estimate.trajectories -
         0.5 * DegreesOfFreedom(estimate.parameters.degree, estimate.parameters.kind) *
             std::log(estimate.mean_steps);
}

}  // namespace trajbench::analysis
