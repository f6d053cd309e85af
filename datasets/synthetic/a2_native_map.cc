#include "datasets/synthetic/a2_native_map.h"

#include <algorithm>
#include <numeric>

#include "datasets/synthetic/lane_pieces.h"

namespace trajbench::synthetic {
namespace {

scene::MapPoints OnGround(const Points2& points, const MapFrame& frame) {
  scene::MapPoints out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) out.push_back(frame.ToMapOnGround(p));
  return out;
}

scene::MapPoints FlatZ(const Points2& points, const MapFrame& frame) {
  scene::MapPoints out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d m = frame.ToMap(p);
    out.emplace_back(m.x(), m.y(), 0.0);
  }
  return out;
}

// Mark types of an arm lane's left and right boundaries.
std::pair<std::string, std::string> MarkTypes(const RoadNetwork& net, const NetworkLane& lane) {
  if (lane.connector) return {"NONE", "NONE"};
  const Arm& arm = net.arms[lane.arm];
  if (lane.kind == LaneKind::kBike) return {"SOLID_WHITE", "NONE"};
  const std::string left = lane.lane_number == 0 ? "DOUBLE_SOLID_YELLOW" : "DASHED_WHITE";
  const std::string right =
      lane.lane_number + 1 == arm.lanes_per_direction ? "SOLID_WHITE" : "DASHED_WHITE";
  return {left, right};
}

// The same-direction arm lane `step` positions outwards (+1) or inwards (-1) from `lane`, or -1.
int NeighbourLane(const RoadNetwork& net, int lane, int step) {
  const NetworkLane& l = net.lanes[lane];
  if (l.connector) return -1;
  const Arm& arm = net.arms[l.arm];
  const std::vector<int>& lanes = l.inbound ? arm.inbound_lanes : arm.outbound_lanes;
  const int bike = l.inbound ? arm.inbound_bike : arm.outbound_bike;
  const int position = l.kind == LaneKind::kBike ? arm.lanes_per_direction : l.lane_number;
  const int target = position + step;
  if (target < 0) return -1;
  if (target < arm.lanes_per_direction) return lanes[target];
  return target == arm.lanes_per_direction ? bike : -1;
}

scene::RawPolygon ArmOutline(const RoadNetwork& net, int a, const MapFrame& frame, int64_t id) {
  const Arm& arm = net.arms[a];
  const double h = arm.RoadHalfWidth();
  Points2 outline = arm.reference.SampleOffset(-kCrosswalkOuter - 1.0, arm.length, 5.0, -h);
  Points2 left = arm.reference.SampleOffset(-kCrosswalkOuter - 1.0, arm.length, 5.0, h);
  outline.insert(outline.end(), left.rbegin(), left.rend());
  return {id, OnGround(outline, frame)};
}

}  // namespace

NativeMap BuildA2Map(const RoadNetwork& net, const DomainConfig& config, const MapFrame& frame,
                     Rng& rng) {
  NativeMap out;
  IdSource ids(rng.UniformInt(10'000'000, 90'000'000), 40, rng);
  const double segment = config.lane_segment_length;
  const int num_lanes = static_cast<int>(net.lanes.size());
  out.lane_piece_ids.resize(num_lanes);
  for (int i = 0; i < num_lanes; ++i) {
    for (size_t k = 0; k < LanePieceRanges(net, i, segment).size(); ++k) {
      out.lane_piece_ids[i].push_back(ids.Next());
    }
  }
  for (int i = 0; i < num_lanes; ++i) {
    const NetworkLane& lane = net.lanes[i];
    const auto ranges = LanePieceRanges(net, i, segment);
    const auto [left_mark, right_mark] = MarkTypes(net, lane);
    const int left_lane = NeighbourLane(net, i, -1);
    const int right_lane = NeighbourLane(net, i, +1);
    for (size_t k = 0; k < ranges.size(); ++k) {
      const auto [from, to] = ranges[k];
      const double spacing = config.point_spacing * rng.Uniform(0.7, 1.3);
      scene::RawLane raw;
      raw.id = out.lane_piece_ids[i][k];
      raw.type = lane.kind == LaneKind::kBike ? scene::MapElementType::kBikeLane
                                              : scene::MapElementType::kVehicleLane;
      raw.centerline = FlatZ(lane.path.Sample(from, to, spacing), frame);
      raw.centerline_source = scene::CenterlineSource::kStored;
      raw.left_boundary =
          OnGround(lane.path.SampleOffset(from, to, spacing, lane.width / 2), frame);
      raw.right_boundary =
          OnGround(lane.path.SampleOffset(from, to, spacing, -lane.width / 2), frame);
      raw.left_mark_type = left_mark;
      raw.right_mark_type = right_mark;
      raw.is_intersection = lane.connector && net.junction;
      if (k > 0) {
        raw.predecessors.push_back(out.lane_piece_ids[i][k - 1]);
      } else {
        for (int p : lane.predecessors) raw.predecessors.push_back(out.lane_piece_ids[p].back());
      }
      if (k + 1 < ranges.size()) {
        raw.successors.push_back(out.lane_piece_ids[i][k + 1]);
      } else {
        for (int s : lane.successors) raw.successors.push_back(out.lane_piece_ids[s].front());
      }
      if (left_lane >= 0) {
        scene::RawLaneNeighbor n;
        n.feature_id = out.lane_piece_ids[left_lane][k];
        raw.left_neighbors.push_back(n);
      }
      if (right_lane >= 0) {
        scene::RawLaneNeighbor n;
        n.feature_id = out.lane_piece_ids[right_lane][k];
        raw.right_neighbors.push_back(n);
      }
      out.map.lanes.push_back(std::move(raw));
    }
  }
  for (const Crosswalk& crosswalk : net.crosswalks) {
    out.map.crosswalks.push_back(
        {ids.Next(), OnGround(Points2(crosswalk.polygon.begin(), crosswalk.polygon.end()), frame)});
  }
  for (int a = 0; a < static_cast<int>(net.arms.size()); ++a) {
    out.map.drivable_areas.push_back(ArmOutline(net, a, frame, ids.Next()));
  }
  Points2 junction;
  for (int a = 0; a < static_cast<int>(net.arms.size()); ++a) {
    const double h = net.arms[a].RoadHalfWidth();
    junction.push_back(net.ArmPoint(a, 0.0, -h));
    junction.push_back(net.ArmPoint(a, 0.0, h));
  }
  out.map.drivable_areas.push_back({ids.Next(), OnGround(junction, frame)});
  return out;
}

}  // namespace trajbench::synthetic
