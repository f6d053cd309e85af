#include "datasets/synthetic/road_network.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace trajbench::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDenseSpacing = 0.25;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

Eigen::Vector2d Unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

Path ArcPath(const Eigen::Vector2d& start, double heading, double curvature, double length) {
  const int n = std::max(2, static_cast<int>(std::ceil(length / 0.5)) + 1);
  Points2 points;
  points.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double s = length * i / (n - 1);
    if (std::abs(curvature) < 1e-9) {
      points.push_back(start + s * Unit(heading));
    } else {
      const double h = heading + curvature * s;
      points.push_back(start + Eigen::Vector2d(std::sin(h) - std::sin(heading),
                                               std::cos(heading) - std::cos(h)) /
                                   curvature);
    }
  }
  return Path(points);
}

// A cubic Bezier from p0 (heading h0) to p1 (heading h1) whose control arms approximate a circular
// arc for the turn angle between the headings.
Path BezierPath(const Eigen::Vector2d& p0, double h0, const Eigen::Vector2d& p1, double h1) {
  const double chord = (p1 - p0).norm();
  const double turn = std::abs(WrapAngle(h1 - h0));
  const double arm = turn < 1e-3
                         ? chord / 3.0
                         : 4.0 / 3.0 * std::tan(turn / 4.0) * chord / (2.0 * std::sin(turn / 2.0));
  const Eigen::Vector2d c0 = p0 + arm * Unit(h0);
  const Eigen::Vector2d c1 = p1 - arm * Unit(h1);
  const int n = std::max(8, static_cast<int>(std::ceil(chord * 1.6 / kDenseSpacing)));
  Points2 points;
  points.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = static_cast<double>(i) / n;
    const double u = 1.0 - t;
    points.push_back(u * u * u * p0 + 3 * u * u * t * c0 + 3 * u * t * t * c1 + t * t * t * p1);
  }
  return Path(points);
}

std::vector<double> ArmAngles(const DomainConfig& config, int arms, Rng& rng) {
  const double base = rng.Uniform(-kPi, kPi);
  const double jitter = config.max_arm_angle_jitter;
  std::vector<double> angles;
  if (arms == 2) {
    angles = {base, base + kPi + rng.Uniform(-0.7, 0.7)};
  } else if (arms == 3) {
    if (rng.Bernoulli(0.7)) {  // T junction: a through road and a side road
      angles = {base, base + kPi + rng.Uniform(-jitter, jitter),
                base + kPi / 2 + rng.Uniform(-jitter, jitter)};
    } else {  // Y junction
      for (int k = 0; k < 3; ++k)
        angles.push_back(base + 2 * kPi * k / 3 + rng.Uniform(-jitter, jitter));
    }
  } else {
    for (int k = 0; k < 4; ++k) angles.push_back(base + kPi / 2 * k + rng.Uniform(-jitter, jitter));
  }
  for (double& angle : angles) angle = WrapAngle(angle);
  std::sort(angles.begin(), angles.end());
  return angles;
}

int AddLane(RoadNetwork& net, NetworkLane lane) {
  net.lanes.push_back(std::move(lane));
  return static_cast<int>(net.lanes.size()) - 1;
}

void AddArmLanes(RoadNetwork& net, int arm_index) {
  Arm& arm = net.arms[arm_index];
  for (int inbound = 0; inbound < 2; ++inbound) {
    const double side = inbound ? 1.0 : -1.0;
    for (int n = 0; n <= arm.lanes_per_direction; ++n) {
      const bool bike = n == arm.lanes_per_direction;
      if (bike && !arm.bike_lane) continue;
      NetworkLane lane;
      lane.kind = bike ? LaneKind::kBike : LaneKind::kVehicle;
      lane.width = bike ? kBikeLaneWidth : arm.lane_width;
      lane.offset = side * (bike ? arm.lanes_per_direction * arm.lane_width + kBikeLaneWidth / 2
                                 : (n + 0.5) * arm.lane_width);
      Path path(arm.reference.SampleOffset(0.0, arm.length, kDenseSpacing, lane.offset));
      lane.path = inbound ? path.Reversed() : path;
      lane.speed_limit = bike ? 6.0 : arm.speed_limit;
      lane.arm = arm_index;
      lane.inbound = inbound;
      lane.lane_number = bike ? -1 : n;
      const int id = AddLane(net, std::move(lane));
      Arm& a = net.arms[arm_index];
      if (bike) {
        (inbound ? a.inbound_bike : a.outbound_bike) = id;
      } else {
        (inbound ? a.inbound_lanes : a.outbound_lanes).push_back(id);
      }
    }
  }
}

void Connect(RoadNetwork& net, int from, int to, Turn turn) {
  if (from < 0 || to < 0) return;
  const NetworkLane& a = net.lanes[from];
  const NetworkLane& b = net.lanes[to];
  NetworkLane lane;
  lane.kind = a.kind;
  lane.width = a.width;
  lane.path = BezierPath(a.path.points().back(), a.path.HeadingAt(a.path.Length()),
                         b.path.points().front(), b.path.HeadingAt(0.0));
  lane.speed_limit = std::min(a.speed_limit, b.speed_limit);
  lane.connector = true;
  lane.arm = a.arm;
  lane.to_arm = b.arm;
  lane.turn = turn;
  lane.predecessors = {from};
  lane.successors = {to};
  const int id = AddLane(net, std::move(lane));
  net.lanes[from].successors.push_back(id);
  net.lanes[to].predecessors.push_back(id);
}

void AddConnectors(RoadNetwork& net) {
  const int arms = static_cast<int>(net.arms.size());
  for (int i = 0; i < arms; ++i) {
    const Arm& from = net.arms[i];
    int left_arm = -1;
    int right_arm = -1;
    double left_turn = -1.0;
    double right_turn = 1.0;
    for (int j = 0; j < arms; ++j) {
      if (j == i) continue;
      const Arm& to = net.arms[j];
      const int lanes = std::min(from.lanes_per_direction, to.lanes_per_direction);
      const double turn = WrapAngle(to.angle - from.angle - kPi);
      if (!net.junction || std::abs(turn) < 0.6) {
        for (int n = 0; n < lanes; ++n)
          Connect(net, from.inbound_lanes[n], to.outbound_lanes[n], Turn::kStraight);
        if (from.bike_lane && to.bike_lane)
          Connect(net, from.inbound_bike, to.outbound_bike, Turn::kStraight);
      } else if (turn > 0) {
        Connect(net, from.inbound_lanes[0], to.outbound_lanes[0], Turn::kLeft);
        if (turn > left_turn) {
          left_turn = turn;
          left_arm = j;
        }
      } else {
        Connect(net, from.inbound_lanes.back(), to.outbound_lanes.back(), Turn::kRight);
        if (from.bike_lane && to.bike_lane)
          Connect(net, from.inbound_bike, to.outbound_bike, Turn::kRight);
        if (turn < right_turn) {
          right_turn = turn;
          right_arm = j;
        }
      }
    }
    // Inner lanes of an arm with no straight continuation turn as well.
    const int turn_arm = left_arm >= 0 ? left_arm : right_arm;
    for (int n = 0; n < from.lanes_per_direction && turn_arm >= 0; ++n) {
      const int lane = from.inbound_lanes[n];
      const Arm& to = net.arms[turn_arm];
      if (net.lanes[lane].successors.empty() && n < to.lanes_per_direction) {
        Connect(net, lane, to.outbound_lanes[n], turn_arm == left_arm ? Turn::kLeft : Turn::kRight);
      }
    }
  }
}

void AddCrosswalks(RoadNetwork& net) {
  for (int a = 0; a < static_cast<int>(net.arms.size()); ++a) {
    const double h = net.arms[a].RoadHalfWidth();
    Crosswalk crosswalk;
    crosswalk.arm = a;
    crosswalk.polygon = {net.ArmPoint(a, -kCrosswalkOuter, -h),
                         net.ArmPoint(a, -kCrosswalkOuter, h), net.ArmPoint(a, -kCrosswalkInner, h),
                         net.ArmPoint(a, -kCrosswalkInner, -h)};
    net.crosswalks.push_back(std::move(crosswalk));
  }
}

}  // namespace

double Arm::CarriagewayHalfWidth() const {
  return lanes_per_direction * lane_width + (bike_lane ? kBikeLaneWidth : 0.0);
}

Eigen::Vector2d RoadNetwork::ArmPoint(int arm, double s, double d) const {
  return arms[arm].reference.OffsetPointAt(s, d);
}

RoadNetwork GenerateRoadNetwork(const DomainConfig& config, Rng& rng) {
  RoadNetwork net;
  const int num_arms = rng.Bernoulli(config.bend_probability)        ? 2
                       : rng.Bernoulli(config.three_arm_probability) ? 3
                                                                     : 4;
  net.junction = num_arms >= 3;
  net.signalized = net.junction && rng.Bernoulli(config.signal_probability);
  const std::vector<double> angles = ArmAngles(config, num_arms, rng);
  const int lanes = rng.UniformInt(config.min_lanes_per_direction, config.max_lanes_per_direction);
  const double lane_width = rng.Uniform(config.min_lane_width, config.max_lane_width);
  const bool bike = rng.Bernoulli(config.bike_lane_probability);
  const double speed_limit = rng.Uniform(config.min_speed_limit, config.max_speed_limit);
  for (int k = 0; k < num_arms; ++k) {
    Arm arm;
    arm.angle = angles[k];
    arm.curvature = rng.Uniform(-config.max_arm_curvature, config.max_arm_curvature);
    arm.length = config.arm_length * rng.Uniform(0.9, 1.1);
    arm.lanes_per_direction = lanes;
    arm.lane_width = lane_width;
    arm.bike_lane = bike;
    arm.speed_limit = speed_limit * rng.Uniform(0.9, 1.1);
    net.arms.push_back(std::move(arm));
  }
  // Junction radius: the road edges of neighbouring arms must not meet before the crosswalks.
  double min_gap = 2 * kPi;
  double max_half_width = 0.0;
  for (int k = 0; k < num_arms; ++k) {
    const double next = net.arms[(k + 1) % num_arms].angle;
    double gap = WrapAngle(next - net.arms[k].angle);
    if (gap <= 0) gap += 2 * kPi;
    min_gap = std::min(min_gap, gap);
    max_half_width = std::max(max_half_width, net.arms[k].RoadHalfWidth());
  }
  net.junction_radius = net.junction ? max_half_width / std::tan(std::min(min_gap, 0.8 * kPi) / 2) +
                                           kCrosswalkOuter + 3.0
                                     : 6.0;
  for (int k = 0; k < num_arms; ++k) {
    Arm& arm = net.arms[k];
    arm.reference =
        ArcPath(net.junction_radius * Unit(arm.angle), arm.angle, arm.curvature, arm.length);
    AddArmLanes(net, k);
  }
  AddConnectors(net);
  if (net.junction) AddCrosswalks(net);
  return net;
}

}  // namespace trajbench::synthetic
