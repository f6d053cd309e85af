#include "server/metrics/stats/metric_accumulator.h"

#include <cmath>
#include <cstddef>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

absl::Status ValidateRow(const SceneMetrics& scene) {
  if (scene.scene_id.empty()) {
    return absl::InvalidArgumentError("scene metrics row without a scene id");
  }
  for (const auto& [key, metric] : scene.values) {
    if (!std::isfinite(metric.sum)) {
      return absl::InvalidArgumentError(absl::StrCat("scene ", scene.scene_id, ", metric ", key,
                                                     ": sum is not finite (", metric.sum, ")"));
    }
    if (!std::isfinite(metric.weight) || metric.weight <= 0.0) {
      return absl::InvalidArgumentError(absl::StrCat("scene ", scene.scene_id, ", metric ", key,
                                                     ": weight must be finite and > 0, got ",
                                                     metric.weight));
    }
  }
  for (const auto& [key, curve] : scene.curves) {
    for (size_t step = 0; step < curve.size(); ++step) {
      if (!std::isfinite(curve[step])) {
        return absl::InvalidArgumentError(absl::StrCat("scene ", scene.scene_id, ", curve ", key,
                                                       ", step ", step, ": value is not finite"));
      }
    }
  }
  return absl::OkStatus();
}

absl::Status DuplicateSceneError(const std::string& scene_id) {
  return absl::InvalidArgumentError(
      absl::StrCat("duplicate scene id ", scene_id, ": the accumulator already holds this scene"));
}

}  // namespace

absl::Status MetricAccumulator::Add(const SceneMetrics& scene) {
  if (absl::Status status = ValidateRow(scene); !status.ok()) return status;
  if (Contains(scene.scene_id)) return DuplicateSceneError(scene.scene_id);
  rows_.emplace(scene.scene_id, scene);
  return absl::OkStatus();
}

absl::Status MetricAccumulator::Merge(const MetricAccumulator& other) {
  for (const auto& [scene_id, row] : other.rows_) {
    if (Contains(scene_id)) return DuplicateSceneError(scene_id);
  }
  rows_.insert(other.rows_.begin(), other.rows_.end());
  return absl::OkStatus();
}

MetricAggregate MetricAccumulator::Aggregate() const {
  MetricAggregate aggregate;
  aggregate.scene_count = size();
  std::map<std::string, std::vector<double>> curve_sums;
  for (const auto& [scene_id, row] : rows_) {
    for (const auto& [key, metric] : row.values) {
      AggregateValue& total = aggregate.values[key];
      total.sum += metric.sum;
      total.weight += metric.weight;
      ++total.scenes;
    }
    for (const auto& [key, curve] : row.curves) {
      std::vector<double>& sums = curve_sums[key];
      std::vector<int64_t>& counts = aggregate.curves[key].scenes;
      if (sums.size() < curve.size()) {
        sums.resize(curve.size(), 0.0);
        counts.resize(curve.size(), 0);
      }
      for (size_t step = 0; step < curve.size(); ++step) {
        sums[step] += curve[step];
        ++counts[step];
      }
    }
  }
  for (auto& [key, total] : aggregate.values) total.value = total.sum / total.weight;
  for (auto& [key, curve] : aggregate.curves) {
    const std::vector<double>& sums = curve_sums[key];
    curve.mean.resize(sums.size());
    for (size_t step = 0; step < sums.size(); ++step) {
      curve.mean[step] = sums[step] / static_cast<double>(curve.scenes[step]);
    }
  }
  return aggregate;
}

}  // namespace trajbench::metrics
