#include "server/metrics/stats/bootstrap.h"

#include <cstddef>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/stats/percentile_interval.h"
#include "server/metrics/stats/resampled_totals.h"

namespace trajbench::metrics {

absl::Status ValidateBootstrapOptions(const BootstrapOptions& options) {
  if (options.replicates < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("bootstrap replicates must be >= 1, got ", options.replicates));
  }
  if (!(options.level > 0.0 && options.level < 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("bootstrap level must lie in (0, 1), got ", options.level));
  }
  if (options.threads < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("bootstrap threads must be >= 1, got ", options.threads));
  }
  return absl::OkStatus();
}

absl::StatusOr<std::map<std::string, BootstrapInterval>> BootstrapIntervals(
    const MetricAccumulator& accumulator, const BootstrapOptions& options) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateBootstrapOptions(options));
  if (accumulator.size() == 0) {
    return absl::InvalidArgumentError("bootstrap intervals need at least one scene");
  }
  const MetricAggregate aggregate = accumulator.Aggregate();
  std::map<std::string, size_t> key_index;
  for (const auto& [key, value] : aggregate.values) key_index.emplace(key, key_index.size());
  const size_t key_count = key_index.size();
  std::map<std::string, BootstrapInterval> intervals;
  if (key_count == 0) return intervals;

  // Columns per scene: the key's sum at 2 k, its weight at 2 k + 1 (zeros when absent).
  const size_t columns = 2 * key_count;
  const size_t scene_count = static_cast<size_t>(accumulator.size());
  std::vector<double> rows(scene_count * columns, 0.0);
  size_t scene = 0;
  for (const auto& [scene_id, row] : accumulator.rows()) {
    for (const auto& [key, metric] : row.values) {
      const size_t k = key_index.at(key);
      rows[scene * columns + 2 * k] = metric.sum;
      rows[scene * columns + 2 * k + 1] = metric.weight;
    }
    ++scene;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> totals,
                             ResampledColumnTotals(rows, scene_count, columns, options.replicates,
                                                   options.seed, options.threads));

  std::vector<double> replicate_values;
  for (const auto& [key, k] : key_index) {
    replicate_values.clear();
    for (int r = 0; r < options.replicates; ++r) {
      const double weight = totals[static_cast<size_t>(r) * columns + 2 * k + 1];
      if (weight > 0.0) {
        replicate_values.push_back(totals[static_cast<size_t>(r) * columns + 2 * k] / weight);
      }
    }
    BootstrapInterval& interval = intervals[key];
    interval.estimate = aggregate.values.at(key).value;
    interval.replicates_used = static_cast<int>(replicate_values.size());
    if (replicate_values.empty()) {
      interval.lower = interval.upper = interval.estimate;
    } else {
      std::tie(interval.lower, interval.upper) =
          PercentileInterval(replicate_values, options.level);
    }
  }
  return intervals;
}

}  // namespace trajbench::metrics
