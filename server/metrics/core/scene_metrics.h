// SceneMetrics: the per-scene result of any metric family, the unit that accumulators, the store
// and the clients handle.
//
// Each named value is a ratio sum / weight so that aggregation is exact for both kinds of metric:
// a per-scene mean (weight 1, the dataset value is the mean over scenes) and a pooled rate
// (e.g. actorMR: sum = missed actors, weight = actors; the dataset value is the pooled fraction).
// A metric that does not apply to a scene is absent, not zero. `curves` hold per-step series
// (e.g. the error of the best mode at each horizon step) that aggregate step-wise.
#ifndef TRAJBENCH_SERVER_METRICS_CORE_SCENE_METRICS_H_
#define TRAJBENCH_SERVER_METRICS_CORE_SCENE_METRICS_H_

#include <map>
#include <string>
#include <vector>

namespace trajbench::metrics {

struct MetricValue {
  double sum = 0.0;
  double weight = 0.0;
  double value() const { return sum / weight; }
};

struct SceneMetrics {
  std::string scene_id;
  std::map<std::string, MetricValue> values;
  std::map<std::string, std::vector<double>> curves;

  void Set(const std::string& key, double value) { values[key] = MetricValue{value, 1.0}; }
  void SetRatio(const std::string& key, double sum, double weight) {
    values[key] = MetricValue{sum, weight};
  }
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_CORE_SCENE_METRICS_H_
