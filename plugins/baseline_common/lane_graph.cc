#include "plugins/baseline_common/lane_graph.h"

#include <cmath>

#include "plugins/baseline_common/angles.h"

namespace trajbench::baselines {

LaneGraph LaneGraph::FromScene(const plugin::Scene& scene) {
  LaneGraph graph;
  const trajbench_scene_input& raw = scene.raw();
  const int num_elements = scene.num_map_elements();
  if (num_elements <= 0 || raw.map_point_offsets == nullptr || raw.map_types == nullptr ||
      raw.map_points == nullptr) {
    return graph;
  }
  const int total_points = raw.map_point_offsets[num_elements];
  for (int e = 0; e < num_elements; ++e) {
    const int type = scene.map_type(e);
    if (type != TRAJBENCH_MAP_VEHICLE_LANE && type != TRAJBENCH_MAP_BIKE_LANE &&
        type != TRAJBENCH_MAP_BUS_LANE) {
      continue;
    }
    const int begin = raw.map_point_offsets[e];
    const int end = raw.map_point_offsets[e + 1];
    if (begin < 0 || end > total_points || end - begin < 2) continue;
    std::vector<Eigen::Vector2d> points;
    points.reserve(end - begin);
    for (int i = 0; i < end - begin; ++i) points.emplace_back(scene.map_x(e, i), scene.map_y(e, i));
    Lane lane;
    lane.element = e;
    lane.type = type;
    lane.centerline = Polyline(points);
    if (!lane.centerline.empty()) graph.lanes_.push_back(std::move(lane));
  }
  std::vector<Lane>& lanes = graph.lanes_;
  for (size_t from = 0; from < lanes.size(); ++from) {
    const Eigen::Vector2d end_point = lanes[from].centerline.back();
    const double end_heading = lanes[from].centerline.EndHeading();
    for (size_t to = 0; to < lanes.size(); ++to) {
      if (to == from) continue;
      if ((lanes[to].centerline.front() - end_point).norm() > kSuccessorGap) continue;
      const double turn = WrapAngle(lanes[to].centerline.StartHeading() - end_heading);
      if (std::abs(turn) < kSuccessorHeading)
        lanes[from].successors.push_back(static_cast<int>(to));
    }
  }
  return graph;
}

}  // namespace trajbench::baselines
