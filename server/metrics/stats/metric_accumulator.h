// MetricAccumulator: the per-scene results (SceneMetrics rows) of one evaluation and their
// dataset-level aggregate.
//
// Contract:
// - Add() keeps a copy of the row. A row needs a non-empty scene id that the accumulator does not
//   hold yet, finite sums, finite weights > 0 (a metric that does not apply is absent, not weight
//   0) and finite curve entries; otherwise InvalidArgument naming the scene (and key) and the
//   accumulator is unchanged.
// - Merge() adds every row of `other`. When both hold a scene id it fails with InvalidArgument
// naming
//   the id and adds nothing. Rows are kept ordered by scene id, so an accumulator built by any
//   sequence of Add / Merge calls over the same scenes holds the same rows in the same order and
//   aggregates to bit-identical values.
// - Aggregate(): for every value key, value = (sum of the scenes' sums) / (sum of their weights)
// over
//   the scenes that have the key, `scenes` = the number of those scenes. A per-scene mean (weight
//   1) therefore aggregates to the mean over scenes and a pooled rate (sum = events, weight =
//   trials) to the pooled fraction. For every curve key, mean[s] is the mean of step s over the
//   scenes whose curve has a step s (curves may differ in length) and scenes[s] is how many those
//   are.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_METRIC_ACCUMULATOR_H_
#define TRAJBENCH_SERVER_METRICS_STATS_METRIC_ACCUMULATOR_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "server/metrics/core/scene_metrics.h"

namespace trajbench::metrics {

struct AggregateValue {
  double value = 0.0;   // sum / weight
  double sum = 0.0;     // sum of the scenes' sums
  double weight = 0.0;  // sum of the scenes' weights
  int64_t scenes = 0;   // scenes that have the key
};

struct AggregateCurve {
  std::vector<double> mean;     // per step, over the scenes whose curve has that step
  std::vector<int64_t> scenes;  // per step, how many scenes contributed
};

struct MetricAggregate {
  int64_t scene_count = 0;  // all scenes of the accumulator
  std::map<std::string, AggregateValue> values;
  std::map<std::string, AggregateCurve> curves;
};

class MetricAccumulator {
 public:
  absl::Status Add(const SceneMetrics& scene);
  absl::Status Merge(const MetricAccumulator& other);

  MetricAggregate Aggregate() const;

  // The per-scene rows keyed (and ordered) by scene id.
  const std::map<std::string, SceneMetrics>& rows() const { return rows_; }
  int64_t size() const { return static_cast<int64_t>(rows_.size()); }
  bool Contains(const std::string& scene_id) const { return rows_.count(scene_id) > 0; }

 private:
  std::map<std::string, SceneMetrics> rows_;
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_METRIC_ACCUMULATOR_H_
