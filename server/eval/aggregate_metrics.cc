#include "server/eval/aggregate_metrics.h"

#include "datasets/scene/status_macros.h"
#include "server/metrics/stats/bootstrap.h"

namespace trajbench::eval {

absl::StatusOr<AggregatedMetrics> AggregateWithIntervals(
    const metrics::MetricAccumulator& accumulator, uint64_t seed) {
  AggregatedMetrics aggregated;
  for (const auto& [key, value] : accumulator.Aggregate().values) {
    aggregated.values[key] = value.value;
  }
  metrics::BootstrapOptions bootstrap;
  bootstrap.seed = seed;
  TRAJBENCH_ASSIGN_OR_RETURN(const auto intervals,
                             metrics::BootstrapIntervals(accumulator, bootstrap));
  for (const auto& [key, interval] : intervals) {
    aggregated.ci95[key] = {interval.lower, interval.upper};
  }
  return aggregated;
}

}  // namespace trajbench::eval
