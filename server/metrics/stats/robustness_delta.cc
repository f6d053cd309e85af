#include "server/metrics/stats/robustness_delta.h"

namespace trajbench::metrics {

std::map<std::string, RobustnessDelta> RobustnessDeltas(const MetricAggregate& id,
                                                        const MetricAggregate& ood) {
  std::map<std::string, RobustnessDelta> deltas;
  for (const auto& [key, id_value] : id.values) {
    const auto ood_value = ood.values.find(key);
    if (ood_value == ood.values.end()) continue;
    RobustnessDelta& delta = deltas[key];
    delta.id_value = id_value.value;
    delta.ood_value = ood_value->second.value;
    delta.absolute = delta.ood_value - delta.id_value;
    if (delta.id_value != 0.0) delta.relative_percent = 100.0 * delta.absolute / delta.id_value;
  }
  return deltas;
}

}  // namespace trajbench::metrics
