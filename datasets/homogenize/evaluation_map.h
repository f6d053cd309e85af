// The evaluation map of a scene (SceneTruth::map), what only the scorer sees:
// - road_edges: WO road edges (feature ids kept), counted "map.road_edge.to_evaluation_map"; A2
//   argoverse2::RoadEdgesFromDrivableAreas of the drivable areas (the exterior boundary of their
//   union; ids 0, 1, ... in its order), counted "map.road_edge.from_drivable_areas".
// - drivable_area_boundaries: A2 drivable-area outlines (ids kept, closed, first vertex not
//   repeated), counted "map.drivable_area.to_evaluation_map".
// - signal_lanes: WO surface-street lane centerlines (ids kept), counted
//   "map.lane.signal_lane".
// - traffic_lights: WO dynamic_map_states of native steps 0 .. num_steps - 1 of the window (one
//   entry per history and future step; stop points as x, y); empty for A2.
// No element has pieces.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_EVALUATION_MAP_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_EVALUATION_MAP_H_

#include "datasets/homogenize/homogenize_outcome.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

// For a scene that passed ValidateRawScene and a window that fits it.
scene::EvaluationMap BuildEvaluationMap(const scene::RawScene& raw, const StepWindow& window,
                                        DecisionCounts* decisions);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_EVALUATION_MAP_H_
