// The dataset values of an evaluation: the aggregate of the per-scene rows (MetricAccumulator)
// and a seeded bootstrap 95 % interval per value key (1000 replicates, bootstrap.h).
#ifndef TRAJBENCH_SERVER_EVAL_AGGREGATE_METRICS_H_
#define TRAJBENCH_SERVER_EVAL_AGGREGATE_METRICS_H_

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::eval {

struct AggregatedMetrics {
  std::map<std::string, double> values;                   // key -> dataset value
  std::map<std::string, std::pair<double, double>> ci95;  // key -> (lower, upper)
};

// InvalidArgument on an empty accumulator (there is nothing to resample).
absl::StatusOr<AggregatedMetrics> AggregateWithIntervals(
    const metrics::MetricAccumulator& accumulator, uint64_t seed);

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_AGGREGATE_METRICS_H_
