// Turning scores into mode probabilities that are finite, non-negative and sum to 1.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_PROBABILITIES_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_PROBABILITIES_H_

#include <vector>

namespace trajbench::baselines {

// exp(log_weight - max) normalised; non-finite entries get weight 0; all equal when nothing is
// left (or the input is all non-finite). Empty in, empty out.
std::vector<double> SoftmaxOfLogWeights(const std::vector<double>& log_weights);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_PROBABILITIES_H_
