// Percentile-method confidence intervals from bootstrap replicates.
//
// Quantile(sorted, p): the p-quantile (0 <= p <= 1) of ascending, non-empty `sorted` by linear
// interpolation between order statistics: h = (m - 1) p, q = x[floor h] + (h - floor h) (x[floor h
// + 1] - x[floor h]) (Hyndman and Fan type 7, the default of R and NumPy).
// PercentileInterval(values, level): sorts `values` (non-empty) and returns the
// (1 - level) / 2 and (1 + level) / 2 quantiles as {lower, upper}; 0 < level < 1.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_PERCENTILE_INTERVAL_H_
#define TRAJBENCH_SERVER_METRICS_STATS_PERCENTILE_INTERVAL_H_

#include <utility>
#include <vector>

namespace trajbench::metrics {

double Quantile(const std::vector<double>& sorted, double p);

std::pair<double, double> PercentileInterval(std::vector<double> values, double level);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_PERCENTILE_INTERVAL_H_
