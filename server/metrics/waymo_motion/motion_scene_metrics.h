// MotionSceneMetrics: the per-scene part of the WO motion challenge metrics, for the store and the
// per-scene rows: a SceneMetrics (scene_id = the scenario id) with the ratio values
//   waymo.minADE@<step>, waymo.minFDE@<step>, waymo.miss_rate@<step>, waymo.overlap_rate@<step>
// = sum over the objects of the scenario where the value is present / their count, pooled over
// object types (so a mean over scenes of these ratios weights every object alike, unlike the
// challenge's mean over object types in MotionMetricsAccumulator). A value with no object is
// absent. mAP and soft mAP have no per-scene value: they are dataset-level values (one
// precision-recall curve over the samples of all scenarios), reported by the accumulator only.
// Steps beyond the config's measurement steps are ignored; missing ones are absent.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENE_METRICS_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENE_METRICS_H_

#include "server/metrics/core/scene_metrics.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"
#include "server/metrics/waymo_motion/motion_scenario_score.h"

namespace trajbench::metrics {

SceneMetrics MotionSceneMetrics(const MotionScenarioScore& score,
                                const MotionMetricsConfig& config);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_SCENE_METRICS_H_
