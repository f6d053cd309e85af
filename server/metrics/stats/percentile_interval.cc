#include "server/metrics/stats/percentile_interval.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace trajbench::metrics {

double Quantile(const std::vector<double>& sorted, double p) {
  const double position = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const size_t below = static_cast<size_t>(std::floor(position));
  if (below + 1 >= sorted.size()) return sorted.back();
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[below + 1] - sorted[below]);
}

std::pair<double, double> PercentileInterval(std::vector<double> values, double level) {
  std::sort(values.begin(), values.end());
  return {Quantile(values, 0.5 * (1.0 - level)), Quantile(values, 0.5 * (1.0 + level))};
}

}  // namespace trajbench::metrics
