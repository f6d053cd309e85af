// Paired bootstrap comparison of two evaluations (A, B) on the same scenes.
//
// PairedBootstrap(a, b, options): the scene id sets of `a` and `b` must be equal, else
// InvalidArgument naming a scene id that one of them lacks. For every value key that at least one
// scene has in both A and B, over the scenes that have the key in both (`scenes`):
// - difference = ratio_B - ratio_A, each ratio being (sum of sums) / (sum of weights) over those
//   scenes (equal to Aggregate(B) - Aggregate(A) whenever each scene has the key in both or
//   neither);
// - a replicate draws all scenes with replacement, the same draw for A and B, and recomputes the
//   difference over the drawn scenes that have the key in both; replicates that drew none of them
//   are left out for that key (`replicates_used` counts the others; if none is left,
//   lower = upper = difference);
// - lower / upper: percentile interval of the replicate differences at `options.level`
//   (see percentile_interval.h);
// - p_value: with m = replicates_used, p = min(1, 2 * #{replicates with difference <= 0} / m) when
//   difference > 0, p = min(1, 2 * #{replicates with difference >= 0} / m) when difference < 0, and
//   p = 1 when difference == 0 or m == 0. Ties with zero count as the opposite sign, so a
//   difference that every replicate reproduces with its sign gets p = 0.
// Deterministic for a seed; independent of `threads`. InvalidArgument also on empty inputs and on
// invalid options (see ValidateBootstrapOptions).
#ifndef TRAJBENCH_SERVER_METRICS_STATS_PAIRED_BOOTSTRAP_H_
#define TRAJBENCH_SERVER_METRICS_STATS_PAIRED_BOOTSTRAP_H_

#include <cstdint>
#include <map>
#include <string>

#include "absl/status/statusor.h"
#include "server/metrics/stats/bootstrap.h"
#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::metrics {

struct PairedDifference {
  double difference = 0.0;  // B - A
  double lower = 0.0;
  double upper = 0.0;
  double p_value = 1.0;
  int64_t scenes = 0;
  int replicates_used = 0;
};

absl::StatusOr<std::map<std::string, PairedDifference>> PairedBootstrap(
    const MetricAccumulator& a, const MetricAccumulator& b, const BootstrapOptions& options);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_PAIRED_BOOTSTRAP_H_
