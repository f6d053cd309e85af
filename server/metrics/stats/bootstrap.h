// Seeded bootstrap confidence intervals of the aggregate metric values, over scenes.
//
// BootstrapIntervals(accumulator, options): for every value key of accumulator.Aggregate() (curves
// are not covered), a percentile-method interval at `options.level`:
// - a replicate draws accumulator.size() scenes with replacement from all scenes (one draw shared
//   by every key, see ResampledColumnTotals) and recomputes the key's ratio aggregate
//   (sum of sums / sum of weights over the drawn scenes that have the key);
// - a replicate that drew no scene having the key has no value for it and is left out for that
//   key (`replicates_used` counts the others; keys present in every scene use all replicates;
//   if no replicate has a value, lower = upper = estimate with replicates_used = 0);
// - lower / upper are the (1 - level) / 2 and (1 + level) / 2 quantiles of the replicate values
//   (see percentile_interval.h); `estimate` is the aggregate over all scenes.
// Deterministic for a seed; independent of `threads`. InvalidArgument on an empty accumulator,
// replicates < 1, level outside (0, 1) or threads < 1.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_BOOTSTRAP_H_
#define TRAJBENCH_SERVER_METRICS_STATS_BOOTSTRAP_H_

#include <cstdint>
#include <map>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::metrics {

struct BootstrapOptions {
  int replicates = 1000;
  double level = 0.95;
  uint64_t seed = 0;
  int threads = 1;
};

struct BootstrapInterval {
  double estimate = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  int replicates_used = 0;
};

absl::Status ValidateBootstrapOptions(const BootstrapOptions& options);

absl::StatusOr<std::map<std::string, BootstrapInterval>> BootstrapIntervals(
    const MetricAccumulator& accumulator, const BootstrapOptions& options);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_BOOTSTRAP_H_
