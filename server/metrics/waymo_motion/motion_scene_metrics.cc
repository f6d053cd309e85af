#include "server/metrics/waymo_motion/motion_scene_metrics.h"

#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

struct Ratio {
  double sum = 0.0;
  double count = 0.0;
  void Add(double value) {
    sum += value;
    count += 1.0;
  }
};

void SetIfPresent(SceneMetrics& metrics, const std::string& key, const Ratio& ratio) {
  if (ratio.count > 0.0) {
    metrics.SetRatio(key, ratio.sum, ratio.count);
  }
}

}  // namespace

SceneMetrics MotionSceneMetrics(const MotionScenarioScore& score,
                                const MotionMetricsConfig& config) {
  SceneMetrics metrics;
  metrics.scene_id = score.scenario_id;
  for (size_t s = 0; s < config.measurement_steps.size(); ++s) {
    Ratio min_ade, min_fde, miss, overlap;
    for (const MotionObjectScore& object : score.objects) {
      if (s >= object.steps.size()) {
        continue;
      }
      const MotionStepScore& step = object.steps[s];
      if (step.min_ade.has_value()) {
        min_ade.Add(*step.min_ade);
      }
      if (step.min_fde.has_value()) {
        min_fde.Add(*step.min_fde);
      }
      if (step.miss.has_value()) {
        miss.Add(*step.miss ? 1.0 : 0.0);
      }
      overlap.Add(step.overlap ? 1.0 : 0.0);
    }
    const std::string suffix = absl::StrCat("@", config.measurement_steps[s].label);
    SetIfPresent(metrics, absl::StrCat("waymo.minADE", suffix), min_ade);
    SetIfPresent(metrics, absl::StrCat("waymo.minFDE", suffix), min_fde);
    SetIfPresent(metrics, absl::StrCat("waymo.miss_rate", suffix), miss);
    SetIfPresent(metrics, absl::StrCat("waymo.overlap_rate", suffix), overlap);
  }
  return metrics;
}

}  // namespace trajbench::metrics
