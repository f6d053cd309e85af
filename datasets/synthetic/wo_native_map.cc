#include "datasets/synthetic/wo_native_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "datasets/synthetic/lane_pieces.h"

namespace trajbench::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kFreewaySpeed = 17.0;  // [m/s]: faster bend roads are freeways

scene::MapPoints OnGround(const Points2& points, const MapFrame& frame) {
  scene::MapPoints out;
  out.reserve(points.size());
  for (const Eigen::Vector2d& p : points) out.push_back(frame.ToMapOnGround(p));
  return out;
}

Eigen::Vector2d Unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

Points2 Bezier(const Eigen::Vector2d& p0, double h0, const Eigen::Vector2d& p1, double h1,
               double spacing) {
  const double chord = (p1 - p0).norm();
  const Eigen::Vector2d c0 = p0 + chord / 3 * Unit(h0);
  const Eigen::Vector2d c1 = p1 - chord / 3 * Unit(h1);
  const int n = std::max(2, static_cast<int>(std::ceil(chord * 1.3 / spacing)));
  Points2 points;
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double u = 1.0 - t;
    points.push_back(u * u * u * p0 + 3 * u * u * t * c0 + 3 * u * t * t * c1 + t * t * t * p1);
  }
  return points;
}

// A rectangle of the arm: along [s0, s1], across [d0, d1].
Points2 ArmRectangle(const RoadNetwork& net, int arm, double s0, double s1, double d0, double d1) {
  return {net.ArmPoint(arm, s0, d0), net.ArmPoint(arm, s1, d0), net.ArmPoint(arm, s1, d1),
          net.ArmPoint(arm, s0, d1)};
}

// Road lines of one arm side, from the centre line (index 0) outwards: lane dividers, the outer
// lane line and the bike lane's outer line.
struct LineSpec {
  double offset;  // magnitude; the sign is the side's
  scene::WoRoadLineType type;
};

std::vector<LineSpec> ArmLines(const Arm& arm) {
  std::vector<LineSpec> lines = {{0.0, scene::WoRoadLineType::kSolidDoubleYellow}};
  for (int n = 1; n < arm.lanes_per_direction; ++n) {
    lines.push_back({n * arm.lane_width, scene::WoRoadLineType::kBrokenSingleWhite});
  }
  lines.push_back(
      {arm.lanes_per_direction * arm.lane_width, scene::WoRoadLineType::kSolidSingleWhite});
  if (arm.bike_lane) {
    lines.push_back({arm.CarriagewayHalfWidth(), scene::WoRoadLineType::kSolidSingleWhite});
  }
  return lines;
}

class WoMapBuilder {
 public:
  WoMapBuilder(const RoadNetwork& net, const DomainConfig& config, const MapFrame& frame, Rng& rng)
      : net_(net),
        config_(config),
        frame_(frame),
        rng_(rng),
        ids_(rng.UniformInt(1, 300), 3, rng) {}

  NativeMap Build();

 private:
  // lines_[arm][piece][side][index], side 0 = right of the outward direction (outbound lanes).
  void AddArmLinesAndEdges();
  void AddLanes();
  void AddCorners();
  void AddCrosswalksAndSigns();
  void AddBumpsAndDriveways();
  scene::RawBoundarySegment Segment(int64_t feature, int points, scene::WoRoadLineType type) const {
    return {0, points - 1, feature, type};
  }

  const RoadNetwork& net_;
  const DomainConfig& config_;
  const MapFrame& frame_;
  Rng& rng_;
  IdSource ids_;
  NativeMap out_;
  std::vector<std::vector<std::array<std::vector<int64_t>, 2>>> lines_;
  std::vector<std::vector<std::array<int64_t, 2>>> edges_;
};

void WoMapBuilder::AddArmLinesAndEdges() {
  const double segment = config_.lane_segment_length;
  const double edge_start = net_.junction ? -kCrosswalkOuter - 1.0 : 0.0;
  for (int a = 0; a < static_cast<int>(net_.arms.size()); ++a) {
    const Arm& arm = net_.arms[a];
    const int pieces = ArmPieceCount(arm, segment);
    const std::vector<LineSpec> specs = ArmLines(arm);
    lines_.emplace_back(pieces);
    edges_.emplace_back(pieces);
    for (int j = 0; j < pieces; ++j) {
      const double s0 = arm.length * j / pieces;
      const double s1 = arm.length * (j + 1) / pieces;
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? -1.0 : 1.0;
        for (size_t i = 0; i < specs.size(); ++i) {
          if (i == 0 && side == 1) {
            lines_[a][j][1].push_back(lines_[a][j][0][0]);
            continue;
          }
          scene::RawRoadLine line;
          line.id = ids_.Next();
          line.type = specs[i].type;
          line.polyline = OnGround(
              arm.reference.SampleOffset(s0, s1, config_.point_spacing, sign * specs[i].offset),
              frame_);
          lines_[a][j][side].push_back(line.id);
          out_.map.road_lines.push_back(std::move(line));
        }
        scene::RawRoadEdge edge;
        edge.id = ids_.Next();
        edge.type = scene::WoRoadEdgeType::kBoundary;
        Points2 points = arm.reference.SampleOffset(
            j == 0 ? edge_start : s0, s1, config_.point_spacing, sign * arm.RoadHalfWidth());
        if (side == 1) std::reverse(points.begin(), points.end());
        edge.polyline = OnGround(points, frame_);
        edges_[a][j][side] = edge.id;
        out_.map.road_edges.push_back(std::move(edge));
      }
    }
  }
}

void WoMapBuilder::AddLanes() {
  const double segment = config_.lane_segment_length;
  const int num_lanes = static_cast<int>(net_.lanes.size());
  out_.lane_piece_ids.resize(num_lanes);
  std::vector<std::vector<std::pair<double, double>>> ranges(num_lanes);
  for (int i = 0; i < num_lanes; ++i) {
    ranges[i] = LanePieceRanges(net_, i, segment);
    for (size_t k = 0; k < ranges[i].size(); ++k) out_.lane_piece_ids[i].push_back(ids_.Next());
  }
  // Point counts per piece, for the neighbours' index ranges.
  std::vector<std::vector<Points2>> points(num_lanes);
  for (int i = 0; i < num_lanes; ++i) {
    for (const auto& [from, to] : ranges[i]) {
      points[i].push_back(net_.lanes[i].path.Sample(from, to, config_.point_spacing));
    }
  }
  for (int i = 0; i < num_lanes; ++i) {
    const NetworkLane& lane = net_.lanes[i];
    const bool freeway = !net_.junction && lane.speed_limit > kFreewaySpeed;
    const double mph =
        std::max(5.0, std::round(lane.speed_limit / scene::kMetersPerSecondPerMph / 5.0) * 5.0);
    for (size_t k = 0; k < ranges[i].size(); ++k) {
      scene::RawLane raw;
      raw.id = out_.lane_piece_ids[i][k];
      const bool bike = lane.kind == LaneKind::kBike;
      raw.type = bike ? scene::MapElementType::kBikeLane : scene::MapElementType::kVehicleLane;
      raw.wo_type = bike      ? scene::WoLaneType::kBikeLane
                    : freeway ? scene::WoLaneType::kFreeway
                              : scene::WoLaneType::kSurfaceStreet;
      raw.centerline = OnGround(points[i][k], frame_);
      raw.speed_limit = mph * scene::kMetersPerSecondPerMph;
      raw.interpolating = lane.connector && net_.junction;
      if (k > 0) {
        raw.predecessors.push_back(out_.lane_piece_ids[i][k - 1]);
      } else {
        for (int p : lane.predecessors) raw.predecessors.push_back(out_.lane_piece_ids[p].back());
      }
      if (k + 1 < ranges[i].size()) {
        raw.successors.push_back(out_.lane_piece_ids[i][k + 1]);
      } else {
        for (int s : lane.successors) raw.successors.push_back(out_.lane_piece_ids[s].front());
      }
      if (!lane.connector) {
        const Arm& arm = net_.arms[lane.arm];
        const int side = lane.inbound ? 1 : 0;
        const int piece = ArmPieceIndex(net_, i, static_cast<int>(k), segment);
        const std::vector<int64_t>& lines = lines_[lane.arm][piece][side];
        const std::vector<LineSpec> specs = ArmLines(arm);
        const int position = bike ? arm.lanes_per_direction : lane.lane_number;
        const int n = static_cast<int>(points[i][k].size());
        raw.left_boundaries.push_back(Segment(lines[position], n, specs[position].type));
        if (position + 1 < static_cast<int>(lines.size())) {
          raw.right_boundaries.push_back(Segment(lines[position + 1], n, specs[position + 1].type));
        } else {
          raw.right_boundaries.push_back(
              Segment(edges_[lane.arm][piece][side], n, scene::WoRoadLineType::kUnknown));
        }
        const std::vector<int>& same = lane.inbound ? arm.inbound_lanes : arm.outbound_lanes;
        const int bike_lane = lane.inbound ? arm.inbound_bike : arm.outbound_bike;
        auto neighbour = [&](int other, int line_index) {
          scene::RawLaneNeighbor nb;
          nb.feature_id = out_.lane_piece_ids[other][k];
          nb.self_start_index = 0;
          nb.self_end_index = n - 1;
          nb.neighbor_start_index = 0;
          nb.neighbor_end_index = static_cast<int32_t>(points[other][k].size()) - 1;
          nb.boundaries.push_back(Segment(lines[line_index], n, specs[line_index].type));
          return nb;
        };
        if (position > 0) raw.left_neighbors.push_back(neighbour(same[position - 1], position));
        const int right = position + 1 < arm.lanes_per_direction    ? same[position + 1]
                          : position + 1 == arm.lanes_per_direction ? bike_lane
                                                                    : -1;
        if (right >= 0) raw.right_neighbors.push_back(neighbour(right, position + 1));
      }
      out_.map.lanes.push_back(std::move(raw));
    }
  }
}

void WoMapBuilder::AddCorners() {
  const int arms = static_cast<int>(net_.arms.size());
  const double s = net_.junction ? -kCrosswalkOuter - 1.0 : 0.0;
  for (int k = 0; k < arms; ++k) {
    const int next = (k + 1) % arms;
    const Arm& a = net_.arms[k];
    const Arm& b = net_.arms[next];
    scene::RawRoadEdge edge;
    edge.id = ids_.Next();
    edge.type = scene::WoRoadEdgeType::kBoundary;
    edge.polyline =
        OnGround(Bezier(net_.ArmPoint(k, s, a.RoadHalfWidth()), a.angle + kPi,
                        net_.ArmPoint(next, s, -b.RoadHalfWidth()), b.angle, config_.point_spacing),
                 frame_);
    out_.map.road_edges.push_back(std::move(edge));
  }
}

void WoMapBuilder::AddCrosswalksAndSigns() {
  for (const Crosswalk& crosswalk : net_.crosswalks) {
    out_.map.crosswalks.push_back(
        {ids_.Next(),
         OnGround(Points2(crosswalk.polygon.begin(), crosswalk.polygon.end()), frame_)});
  }
  if (!net_.junction || net_.signalized) return;
  for (int a = 0; a < static_cast<int>(net_.arms.size()); ++a) {
    const Arm& arm = net_.arms[a];
    scene::RawStopSign sign;
    sign.id = ids_.Next();
    sign.position = frame_.ToMapOnGround(net_.ArmPoint(a, 1.0, arm.RoadHalfWidth() + 0.5));
    for (int lane : arm.inbound_lanes) sign.lanes.push_back(out_.lane_piece_ids[lane].back());
    out_.map.stop_signs.push_back(std::move(sign));
  }
}

void WoMapBuilder::AddBumpsAndDriveways() {
  const int arms = static_cast<int>(net_.arms.size());
  if (rng_.Bernoulli(0.25)) {
    const int a = rng_.UniformInt(0, arms - 1);
    const double s = rng_.Uniform(30.0, 80.0);
    const double h = net_.arms[a].CarriagewayHalfWidth();
    out_.map.speed_bumps.push_back(
        {ids_.Next(), OnGround(ArmRectangle(net_, a, s, s + 1.5, -h, h), frame_)});
  }
  const int driveways = rng_.Bernoulli(0.5) ? rng_.UniformInt(1, 4) : 0;
  for (int i = 0; i < driveways; ++i) {
    const int a = rng_.UniformInt(0, arms - 1);
    const double s = rng_.Uniform(20.0, net_.arms[a].length - 10.0);
    const double sign = rng_.Bernoulli(0.5) ? 1.0 : -1.0;
    const double h = net_.arms[a].RoadHalfWidth();
    out_.map.driveways.push_back(
        {ids_.Next(),
         OnGround(ArmRectangle(net_, a, s, s + 4.0, sign * h, sign * (h + 6.0)), frame_)});
  }
}

NativeMap WoMapBuilder::Build() {
  AddArmLinesAndEdges();
  AddLanes();
  AddCorners();
  AddCrosswalksAndSigns();
  AddBumpsAndDriveways();
  return std::move(out_);
}

}  // namespace

NativeMap BuildWoMap(const RoadNetwork& network, const DomainConfig& config, const MapFrame& frame,
                     Rng& rng) {
  return WoMapBuilder(network, config, frame, rng).Build();
}

std::vector<scene::RawDynamicMapState> WoSignalStates(const RoadNetwork& network,
                                                      const NativeMap& map,
                                                      const SignalPlan& signals,
                                                      const MapFrame& frame, int num_steps,
                                                      double dt) {
  std::vector<scene::RawDynamicMapState> states(num_steps);
  if (!network.signalized) return states;
  for (int step = 0; step < num_steps; ++step) {
    for (int i = 0; i < static_cast<int>(network.lanes.size()); ++i) {
      const NetworkLane& lane = network.lanes[i];
      if (!lane.connector || lane.kind != LaneKind::kVehicle) continue;
      const bool arrow = lane.turn == Turn::kLeft;
      scene::TrafficSignalState state;
      switch (signals.LightAt(lane.arm, step * dt)) {
        case Light::kGreen:
          state = arrow ? scene::TrafficSignalState::kArrowGo : scene::TrafficSignalState::kGo;
          break;
        case Light::kYellow:
          state = arrow ? scene::TrafficSignalState::kArrowCaution
                        : scene::TrafficSignalState::kCaution;
          break;
        default:
          state = arrow ? scene::TrafficSignalState::kArrowStop : scene::TrafficSignalState::kStop;
          break;
      }
      states[step].lane_states.push_back(
          {map.lane_piece_ids[i].front(), state, frame.ToMapOnGround(lane.path.points().front())});
    }
  }
  return states;
}

}  // namespace trajbench::synthetic
