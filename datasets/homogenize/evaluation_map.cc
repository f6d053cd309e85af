#include "datasets/homogenize/evaluation_map.h"

#include <cstdint>
#include <utility>
#include <vector>

#include "datasets/argoverse2/a2_road_edges.h"

namespace trajbench::homogenize {
namespace {

scene::MapElement Element(int64_t id, scene::MapElementType type, scene::Polyline polyline) {
  scene::MapElement element;
  element.id = id;
  element.type = type;
  element.polyline = std::move(polyline);
  return element;
}

std::vector<std::vector<scene::TrafficLightState>> SliceTrafficLights(
    const std::vector<scene::RawDynamicMapState>& states, int num_steps) {
  std::vector<std::vector<scene::TrafficLightState>> lights;
  if (states.empty()) return lights;
  lights.resize(num_steps);
  for (int step = 0; step < num_steps; ++step) {
    std::vector<scene::TrafficLightState>& step_lights = lights[step];
    step_lights.reserve(states[step].lane_states.size());
    for (const scene::RawSignalState& signal : states[step].lane_states) {
      scene::TrafficLightState& light = step_lights.emplace_back();
      light.lane_id = signal.lane;
      light.state = signal.state;
      if (signal.stop_point.has_value()) light.stop_point = signal.stop_point->head<2>();
    }
  }
  return lights;
}

void AddWaymoElements(const scene::RawMap& map, DecisionCounts* decisions,
                      scene::EvaluationMap* evaluation) {
  evaluation->road_edges.reserve(map.road_edges.size());
  for (const scene::RawRoadEdge& edge : map.road_edges) {
    evaluation->road_edges.push_back(
        Element(edge.id, scene::MapElementType::kRoadEdge, scene::PolylineFromXyz(edge.polyline)));
  }
  CountDecision(decisions, "map.road_edge.to_evaluation_map",
                static_cast<int64_t>(map.road_edges.size()));
  for (const scene::RawLane& lane : map.lanes) {
    if (lane.wo_type != scene::WoLaneType::kSurfaceStreet || lane.centerline.empty()) continue;
    evaluation->signal_lanes.push_back(
        Element(lane.id, lane.type, scene::PolylineFromXyz(lane.centerline)));
  }
  CountDecision(decisions, "map.lane.signal_lane",
                static_cast<int64_t>(evaluation->signal_lanes.size()));
}

void AddArgoverse2Elements(const scene::RawMap& map, DecisionCounts* decisions,
                           scene::EvaluationMap* evaluation) {
  std::vector<scene::Polyline> edges = argoverse2::RoadEdgesFromDrivableAreas(map.drivable_areas);
  evaluation->road_edges.reserve(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    evaluation->road_edges.push_back(
        Element(static_cast<int64_t>(i), scene::MapElementType::kRoadEdge, std::move(edges[i])));
  }
  CountDecision(decisions, "map.road_edge.from_drivable_areas",
                static_cast<int64_t>(evaluation->road_edges.size()));
  evaluation->drivable_area_boundaries.reserve(map.drivable_areas.size());
  for (const scene::RawPolygon& area : map.drivable_areas) {
    evaluation->drivable_area_boundaries.push_back(
        Element(area.id, scene::MapElementType::kDrivableAreaBoundary,
                scene::PolylineFromXyz(area.polygon)));
  }
  CountDecision(decisions, "map.drivable_area.to_evaluation_map",
                static_cast<int64_t>(map.drivable_areas.size()));
}

}  // namespace

scene::EvaluationMap BuildEvaluationMap(const scene::RawScene& raw, const StepWindow& window,
                                        DecisionCounts* decisions) {
  scene::EvaluationMap evaluation;
  if (raw.dataset == scene::DatasetId::kWaymo) {
    AddWaymoElements(raw.map, decisions, &evaluation);
  } else {
    AddArgoverse2Elements(raw.map, decisions, &evaluation);
  }
  evaluation.traffic_lights = SliceTrafficLights(raw.dynamic_map_states, window.num_steps());
  return evaluation;
}

}  // namespace trajbench::homogenize
