// ID / OoD robustness: how much an aggregate metric changes from the in-distribution (ID)
// evaluation to the out-of-distribution (OoD) one, e.g. Delta minADE_6 of a model trained on A2
// when tested on WO instead of A2.
//
// RobustnessDeltas(id, ood): for every value key present in both aggregates,
// absolute = ood - id and relative_percent = 100 * (ood - id) / id, absent when id == 0 (the
// relative change is undefined). Keys in only one of them are left out.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_ROBUSTNESS_DELTA_H_
#define TRAJBENCH_SERVER_METRICS_STATS_ROBUSTNESS_DELTA_H_

#include <map>
#include <optional>
#include <string>

#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::metrics {

struct RobustnessDelta {
  double id_value = 0.0;
  double ood_value = 0.0;
  double absolute = 0.0;                   // ood - id
  std::optional<double> relative_percent;  // 100 (ood - id) / id; absent when id == 0
};

std::map<std::string, RobustnessDelta> RobustnessDeltas(const MetricAggregate& id,
                                                        const MetricAggregate& ood);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_ROBUSTNESS_DELTA_H_
