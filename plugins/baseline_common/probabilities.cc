#include "plugins/baseline_common/probabilities.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trajbench::baselines {

std::vector<double> SoftmaxOfLogWeights(const std::vector<double>& log_weights) {
  std::vector<double> probabilities(log_weights.size(), 0.0);
  if (log_weights.empty()) return probabilities;
  double max_log = -std::numeric_limits<double>::infinity();
  for (double w : log_weights) {
    if (std::isfinite(w)) max_log = std::max(max_log, w);
  }
  double total = 0.0;
  if (std::isfinite(max_log)) {
    for (size_t i = 0; i < log_weights.size(); ++i) {
      if (std::isfinite(log_weights[i])) probabilities[i] = std::exp(log_weights[i] - max_log);
      total += probabilities[i];
    }
  }
  if (!(total > 0.0) || !std::isfinite(total)) {
    std::fill(probabilities.begin(), probabilities.end(), 1.0 / log_weights.size());
    return probabilities;
  }
  for (double& p : probabilities) p /= total;
  return probabilities;
}

}  // namespace trajbench::baselines
