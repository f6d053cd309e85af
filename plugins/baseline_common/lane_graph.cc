#include "plugins/baseline_common/lane_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "plugins/baseline_common/angles.h"

namespace trajbench::baselines {
namespace {

// Cell coordinates are clamped to this magnitude before becoming integers: far-away points then
// share border cells (slower, still exact, since every candidate's distance is checked).
constexpr double kMaxCellCoordinate = 1e15;

int64_t CellCoordinate(double value) {
  return static_cast<int64_t>(
      std::clamp(std::floor(value / kSuccessorGap), -kMaxCellCoordinate, kMaxCellCoordinate));
}

// One key per cell: x in the high 32 bits, y in the low 32 bits (wrapping is harmless, it only
// merges cells).
uint64_t CellKey(int64_t cx, int64_t cy) {
  return (static_cast<uint64_t>(cx) << 32) ^ (static_cast<uint64_t>(cy) & 0xffffffffull);
}

}  // namespace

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
  if (lanes.size() > static_cast<size_t>(kMaxLanes)) {
    throw plugin::Error(TRAJBENCH_INVALID_ARGUMENT,
                        "scene " + std::string(scene.id()) + ": " + std::to_string(lanes.size()) +
                            " lanes, more than the " + std::to_string(kMaxLanes) + " supported");
  }
  std::unordered_map<uint64_t, std::vector<int>> starts;
  for (size_t lane = 0; lane < lanes.size(); ++lane) {
    const Eigen::Vector2d& start = lanes[lane].centerline.front();
    starts[CellKey(CellCoordinate(start.x()), CellCoordinate(start.y()))].push_back(
        static_cast<int>(lane));
  }
  std::vector<std::pair<double, int>> found;
  for (size_t from = 0; from < lanes.size(); ++from) {
    const Eigen::Vector2d end_point = lanes[from].centerline.back();
    const double end_heading = lanes[from].centerline.EndHeading();
    const int64_t cx = CellCoordinate(end_point.x());
    const int64_t cy = CellCoordinate(end_point.y());
    found.clear();
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const auto cell = starts.find(CellKey(cx + dx, cy + dy));
        if (cell == starts.end()) continue;
        for (int to : cell->second) {
          if (to == static_cast<int>(from)) continue;
          const double gap = (lanes[to].centerline.front() - end_point).norm();
          if (!(gap <= kSuccessorGap)) continue;
          const double turn = WrapAngle(lanes[to].centerline.StartHeading() - end_heading);
          if (std::abs(turn) < kSuccessorHeading) found.emplace_back(gap, to);
        }
      }
    }
    // Each lane sits in one cell and the nine keys differ, so no lane is found twice. Nearest
    // first, then by lane order.
    std::sort(found.begin(), found.end());
    for (const auto& [gap, to] : found) {
      if (static_cast<int>(lanes[from].successors.size()) >= kMaxSuccessors) break;
      lanes[from].successors.push_back(to);
    }
  }
  return graph;
}

}  // namespace trajbench::baselines
