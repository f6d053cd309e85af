// Off-road count of a joint prediction against the scene's road edges (the rule is in
// scene_consistency.h): agent a is off road in mode m when at some future step its box (truth
// length, width, height; predicted x, y, heading; z = 0) has RoadEdgeIndex::BoxSignedDistance
// > 0. The distance is float32, as the Waymo Sim Agents reference that the index follows.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_OFFROAD_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_OFFROAD_H_

#include <optional>
#include <span>

#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"
#include "server/metrics/core/prediction.h"
#include "server/metrics/marginal/scene_consistency.h"

namespace trajbench::metrics {

// Over `modes` x the agents `agents` (scene indices) held at prediction slots `slots` (parallel
// to `agents`); the prediction is assumed validated and the truth shapes checked. Absent when
// truth.map.road_edges has no polyline with 2 or more points; an error from building the index
// is returned as is.
absl::StatusOr<std::optional<PairCount>> CountOffroad(const scene::Scene& scene,
                                                      const Prediction& prediction,
                                                      std::span<const int> modes,
                                                      std::span<const int> agents,
                                                      std::span<const int> slots);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_OFFROAD_H_
