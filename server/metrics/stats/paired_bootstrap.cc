#include "server/metrics/stats/paired_bootstrap.h"

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/stats/percentile_interval.h"
#include "server/metrics/stats/resampled_totals.h"

namespace trajbench::metrics {
namespace {

absl::Status CheckSameScenes(const MetricAccumulator& a, const MetricAccumulator& b) {
  for (const auto& [scene_id, row] : a.rows()) {
    if (!b.Contains(scene_id)) {
      return absl::InvalidArgumentError(
          absl::StrCat("paired comparison: scene ", scene_id, " is in A but missing from B"));
    }
  }
  for (const auto& [scene_id, row] : b.rows()) {
    if (!a.Contains(scene_id)) {
      return absl::InvalidArgumentError(
          absl::StrCat("paired comparison: scene ", scene_id, " is in B but missing from A"));
    }
  }
  return absl::OkStatus();
}

// Columns per scene and key k: A's sum, A's weight, B's sum, B's weight at 4 k .. 4 k + 3.
constexpr size_t kColumnsPerKey = 4;

double DifferenceFromTotals(const double* key_totals) {
  return key_totals[2] / key_totals[3] - key_totals[0] / key_totals[1];
}

double OppositeSignFraction(double difference, const std::vector<double>& replicate_differences) {
  if (difference == 0.0 || replicate_differences.empty()) return 1.0;
  const auto opposite =
      std::count_if(replicate_differences.begin(), replicate_differences.end(),
                    [difference](double d) { return difference > 0.0 ? d <= 0.0 : d >= 0.0; });
  return std::min(
      1.0, 2.0 * static_cast<double>(opposite) / static_cast<double>(replicate_differences.size()));
}

}  // namespace

absl::StatusOr<std::map<std::string, PairedDifference>> PairedBootstrap(
    const MetricAccumulator& a, const MetricAccumulator& b, const BootstrapOptions& options) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateBootstrapOptions(options));
  TRAJBENCH_RETURN_IF_ERROR(CheckSameScenes(a, b));
  if (a.size() == 0) {
    return absl::InvalidArgumentError("paired comparison needs at least one scene");
  }
  const MetricAggregate aggregate_a = a.Aggregate();
  const MetricAggregate aggregate_b = b.Aggregate();
  std::map<std::string, size_t> key_index;
  for (const auto& [key, value] : aggregate_a.values) {
    if (aggregate_b.values.count(key) > 0) key_index.emplace(key, key_index.size());
  }
  std::map<std::string, PairedDifference> differences;
  if (key_index.empty()) return differences;

  const size_t columns = kColumnsPerKey * key_index.size();
  const size_t scene_count = static_cast<size_t>(a.size());
  std::vector<double> rows(scene_count * columns, 0.0);
  std::vector<double> full_totals(columns, 0.0);
  std::vector<int64_t> paired_scenes(key_index.size(), 0);
  size_t scene = 0;
  // Both row maps are ordered by scene id and hold the same ids, so they advance together.
  auto row_b = b.rows().begin();
  for (const auto& [scene_id, row_a] : a.rows()) {
    for (const auto& [key, metric_a] : row_a.values) {
      const auto k = key_index.find(key);
      if (k == key_index.end()) continue;
      const auto metric_b = row_b->second.values.find(key);
      if (metric_b == row_b->second.values.end()) continue;
      double* cell = rows.data() + scene * columns + kColumnsPerKey * k->second;
      cell[0] = metric_a.sum;
      cell[1] = metric_a.weight;
      cell[2] = metric_b->second.sum;
      cell[3] = metric_b->second.weight;
      for (size_t c = 0; c < kColumnsPerKey; ++c)
        full_totals[kColumnsPerKey * k->second + c] += cell[c];
      ++paired_scenes[k->second];
    }
    ++scene;
    ++row_b;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<double> totals,
                             ResampledColumnTotals(rows, scene_count, columns, options.replicates,
                                                   options.seed, options.threads));

  std::vector<double> replicate_differences;
  for (const auto& [key, k] : key_index) {
    if (paired_scenes[k] == 0) continue;
    replicate_differences.clear();
    for (int r = 0; r < options.replicates; ++r) {
      const double* key_totals =
          totals.data() + static_cast<size_t>(r) * columns + kColumnsPerKey * k;
      if (key_totals[1] > 0.0) replicate_differences.push_back(DifferenceFromTotals(key_totals));
    }
    PairedDifference& result = differences[key];
    result.difference = DifferenceFromTotals(full_totals.data() + kColumnsPerKey * k);
    result.scenes = paired_scenes[k];
    result.replicates_used = static_cast<int>(replicate_differences.size());
    result.p_value = OppositeSignFraction(result.difference, replicate_differences);
    if (replicate_differences.empty()) {
      result.lower = result.upper = result.difference;
    } else {
      std::tie(result.lower, result.upper) =
          PercentileInterval(replicate_differences, options.level);
    }
  }
  return differences;
}

}  // namespace trajbench::metrics
