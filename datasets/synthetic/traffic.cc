#include "datasets/synthetic/traffic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <utility>

namespace trajbench::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kWarmupSteps = 40;
constexpr double kMaxDeceleration = 9.0;      // [m/s^2]
constexpr double kLateralAcceleration = 2.0;  // comfortable in curves [m/s^2]
constexpr double kCurveDeceleration = 1.5;    // before curves [m/s^2]
constexpr double kSpawnDeceleration = 2.5;    // spawned vehicles can stop at the line [m/s^2]
constexpr double kYellowStopDeceleration = 3.5;
constexpr double kRedStopDeceleration = 6.0;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Mover {
  Path route;
  double s = 0.0;
  double v = 0.0;
  double v0 = 0.0;
  bool idm = false;  // vehicles and cyclists; pedestrians and static agents move at v0
  double accel = 1.5;
  double brake = 2.0;
  double headway = 1.4;
  double min_gap = 2.0;
  double stop_s = -1.0;  // stop line on the route (end of the inbound lane), -1 for none
  int stop_arm = -1;
  double junction_end = -1.0;  // end of the connector after the stop line
  double curb_s = -1.0;        // pedestrians: where they wait before crossing, -1 for none
  int crosswalk_arm = -1;
  bool crossing = false;
  double lateral = 0.0;
  double lateral_sigma = 0.0;
  // IDM agents: the highest speed at each metre of the route that still allows slowing down for
  // every curve ahead (index = floor(s); beyond the end the route is straight).
  std::vector<double> curve_speed;
};

struct Pose {
  Eigen::Vector2d position;
  double heading;
  Eigen::Vector2d direction;  // (cos, sin) of the heading
};

double Exponential(Rng& rng, double mean) { return -mean * std::log(1.0 - rng.Uniform()); }

Eigen::Vector2d Unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

class TrafficBuilder {
 public:
  TrafficBuilder(const RoadNetwork& network, const DomainConfig& config, Rng& rng)
      : net_(network), config_(config), rng_(rng) {}

  Traffic Build();

 private:
  int AddAgent(AgentKind kind, double length, double width, double height, Mover mover);
  void SizeFor(AgentKind kind, double& length, double& width, double& height);
  // A route starting on `lane` through up to three successors chosen at random.
  Mover RouteFrom(int lane);
  void ConfigureDriver(AgentKind kind, double speed_limit, Mover& mover);
  bool Free(int lane, double s, double half_length) const;
  void Occupy(int lane, double s, double half_length) {
    occupied_[lane].push_back({s, half_length});
  }
  int SpawnOnLane(AgentKind kind, int lane, double s, double speed_factor);
  void SpawnEgo();
  void SpawnCyclists();
  void SpawnVehicles();
  void SpawnParked();
  void SpawnPedestrians();
  void SpawnStaticObjects();
  Points2 SidewalkPoints(int arm, double side, double from, double to) const;
  void Simulate();
  void StepMover(int index, const std::vector<Pose>& poses, double t);
  double LeaderGap(int index, const std::vector<Pose>& poses, double& leader_speed) const;
  Pose PoseOf(const Mover& mover) const;

  const RoadNetwork& net_;
  const DomainConfig& config_;
  Rng& rng_;
  Traffic traffic_;
  std::vector<Mover> movers_;
  std::map<int, std::vector<std::pair<double, double>>> occupied_;
  std::vector<int> junction_users_;  // per arm: its vehicles inside the junction
};

int TrafficBuilder::AddAgent(AgentKind kind, double length, double width, double height,
                             Mover mover) {
  SimulatedAgent agent;
  agent.kind = kind;
  agent.length = length;
  agent.width = width;
  agent.height = height;
  traffic_.agents.push_back(std::move(agent));
  movers_.push_back(std::move(mover));
  return static_cast<int>(movers_.size()) - 1;
}

void TrafficBuilder::SizeFor(AgentKind kind, double& length, double& width, double& height) {
  switch (kind) {
    case AgentKind::kCar:
    case AgentKind::kParkedCar:
      length = rng_.Uniform(4.2, 5.2);
      width = rng_.Uniform(1.8, 2.1);
      height = rng_.Uniform(1.4, 1.9);
      return;
    case AgentKind::kBus:
      length = rng_.Uniform(10.5, 12.5);
      width = rng_.Uniform(2.45, 2.6);
      height = rng_.Uniform(3.0, 3.4);
      return;
    case AgentKind::kMotorcycle:
      length = rng_.Uniform(2.0, 2.3);
      width = rng_.Uniform(0.8, 1.0);
      height = rng_.Uniform(1.4, 1.6);
      return;
    case AgentKind::kCyclist:
      length = rng_.Uniform(1.7, 1.9);
      width = rng_.Uniform(0.6, 0.8);
      height = rng_.Uniform(1.6, 1.8);
      return;
    case AgentKind::kPedestrian:
      length = rng_.Uniform(0.5, 0.9);
      width = rng_.Uniform(0.5, 0.9);
      height = rng_.Uniform(1.5, 1.9);
      return;
    case AgentKind::kStaticObject:
      length = rng_.Uniform(0.5, 2.0);
      width = rng_.Uniform(0.5, 1.5);
      height = rng_.Uniform(0.5, 1.5);
      return;
  }
}

Mover TrafficBuilder::RouteFrom(int lane) {
  Mover mover;
  const NetworkLane& first = net_.lanes[lane];
  mover.route = first.path;
  if (net_.junction && first.inbound && !first.connector) {
    mover.stop_s = first.path.Length();
    mover.stop_arm = first.arm;
  }
  int current = lane;
  for (int hop = 0; hop < 3 && !net_.lanes[current].successors.empty(); ++hop) {
    const std::vector<int>& next = net_.lanes[current].successors;
    current = next[rng_.UniformInt(0, static_cast<int>(next.size()) - 1)];
    mover.route = mover.route.Then(net_.lanes[current].path);
    if (hop == 0 && mover.stop_s >= 0.0) mover.junction_end = mover.route.Length();
  }
  return mover;
}

void TrafficBuilder::ConfigureDriver(AgentKind kind, double speed_limit, Mover& mover) {
  mover.idm = true;
  if (kind == AgentKind::kCyclist) {
    mover.v0 = rng_.Uniform(3.5, 6.5);
    mover.accel = 1.0;
    mover.brake = 1.5;
    mover.headway = 1.0;
    mover.min_gap = 1.5;
    mover.lateral_sigma = 0.15;
    return;
  }
  mover.v0 = speed_limit * rng_.Uniform(0.85, 1.1) * (kind == AgentKind::kBus ? 0.85 : 1.0);
  mover.accel = kind == AgentKind::kBus ? 1.0 : rng_.Uniform(1.2, 2.0);
  mover.brake = rng_.Uniform(1.8, 2.5);
  mover.headway = rng_.Uniform(1.0, 1.8);
  mover.min_gap = rng_.Uniform(1.5, 2.5);
  mover.lateral_sigma = 0.1;
}

// allowed[i] = min over j >= i of sqrt(v_curve(j)^2 + 2 b (j - i)) with b = kCurveDeceleration,
// by a backward pass over 1 m cells.
std::vector<double> CurveSpeeds(const Path& route) {
  const int cells = static_cast<int>(std::ceil(route.Length())) + 1;
  std::vector<double> allowed(cells);
  double next = kInfinity;
  for (int i = cells - 1; i >= 0; --i) {
    const double curvature = std::max(std::abs(route.CurvatureAt(i + 0.5)), 1e-4);
    const double here = std::sqrt(kLateralAcceleration / curvature);
    next = std::min(here, std::sqrt(next * next + 2.0 * kCurveDeceleration));
    allowed[i] = next;
  }
  return allowed;
}

bool TrafficBuilder::Free(int lane, double s, double half_length) const {
  const auto it = occupied_.find(lane);
  if (it == occupied_.end()) return true;
  for (const auto& [centre, half] : it->second) {
    if (std::abs(centre - s) < half + half_length + 3.0) return false;
  }
  return true;
}

void LimitSpawnSpeed(double half_length, Mover& mover) {
  if (mover.stop_s < 0.0) return;
  const double distance = std::max(0.0, mover.stop_s - mover.s - half_length - 1.0);
  mover.v = std::min(mover.v, std::sqrt(2.0 * kSpawnDeceleration * distance));
}

int TrafficBuilder::SpawnOnLane(AgentKind kind, int lane, double s, double speed_factor) {
  double length, width, height;
  SizeFor(kind, length, width, height);
  Mover mover = RouteFrom(lane);
  ConfigureDriver(kind, net_.lanes[lane].speed_limit, mover);
  mover.s = s;
  mover.v = mover.v0 * speed_factor;
  mover.curve_speed = CurveSpeeds(mover.route);
  LimitSpawnSpeed(length / 2, mover);
  Occupy(lane, s, length / 2);
  return AddAgent(kind, length, width, height, std::move(mover));
}

void TrafficBuilder::SpawnEgo() {
  const int arm = rng_.UniformInt(0, static_cast<int>(net_.arms.size()) - 1);
  const std::vector<int>& lanes = net_.arms[arm].inbound_lanes;
  const int lane = lanes[rng_.UniformInt(0, static_cast<int>(lanes.size()) - 1)];
  const double s = net_.lanes[lane].path.Length() - rng_.Uniform(8.0, 50.0);
  traffic_.ego = SpawnOnLane(AgentKind::kCar, lane, s, rng_.Uniform(0.4, 1.0));
}

void TrafficBuilder::SpawnCyclists() {
  const int count = rng_.UniformInt(0, config_.max_cyclists);
  for (int i = 0; i < count; ++i) {
    const Arm& arm = net_.arms[rng_.UniformInt(0, static_cast<int>(net_.arms.size()) - 1)];
    const bool inbound = rng_.Bernoulli(0.5);
    int lane = inbound ? arm.inbound_bike : arm.outbound_bike;
    if (lane < 0) lane = inbound ? arm.inbound_lanes.back() : arm.outbound_lanes.back();
    const double s = rng_.Uniform(5.0, net_.lanes[lane].path.Length() - 5.0);
    if (Free(lane, s, 1.0)) SpawnOnLane(AgentKind::kCyclist, lane, s, rng_.Uniform(0.6, 1.0));
  }
}

void TrafficBuilder::SpawnVehicles() {
  for (const Arm& arm : net_.arms) {
    for (int inbound = 0; inbound < 2; ++inbound) {
      for (int lane : inbound ? arm.inbound_lanes : arm.outbound_lanes) {
        const double length = net_.lanes[lane].path.Length();
        double s = length - rng_.Uniform(2.0, 8.0);
        double next_speed_cap = kInfinity;
        while (s > 3.0) {
          const double u = rng_.Uniform();
          const AgentKind kind = u < 0.04   ? AgentKind::kBus
                                 : u < 0.07 ? AgentKind::kMotorcycle
                                            : AgentKind::kCar;
          const double half = kind == AgentKind::kBus ? 6.0 : 2.5;
          if (!Free(lane, s, half)) {
            s -= 4.0;
            next_speed_cap = kInfinity;
            continue;
          }
          const int index = SpawnOnLane(kind, lane, s, rng_.Uniform(0.6, 1.0));
          Mover& mover = movers_[index];
          mover.v = std::min(mover.v, next_speed_cap);
          const double gap = mover.min_gap + Exponential(rng_, config_.moving_vehicle_spacing);
          next_speed_cap = std::max(0.0, gap / mover.headway);
          s -= traffic_.agents[index].length / 2 + gap + 2.5;
        }
      }
    }
  }
}

void TrafficBuilder::SpawnParked() {
  for (int a = 0; a < static_cast<int>(net_.arms.size()); ++a) {
    const Arm& arm = net_.arms[a];
    for (double side : {-1.0, 1.0}) {
      if (!rng_.Bernoulli(config_.parked_probability)) continue;
      const double offset = side * (arm.CarriagewayHalfWidth() + kShoulderWidth / 2);
      double s = 15.0 + rng_.Uniform(0.0, 10.0);
      while (s < arm.length - 5.0) {
        double length, width, height;
        SizeFor(AgentKind::kParkedCar, length, width, height);
        if (rng_.Bernoulli(0.6)) {
          const double heading =
              arm.reference.HeadingAt(s) + (side > 0 ? kPi : 0.0) + rng_.Normal(0.0, 0.02);
          const Eigen::Vector2d p = net_.ArmPoint(a, s, offset);
          Mover mover;
          mover.route = Path(Points2{p, p + Unit(heading)});
          AddAgent(AgentKind::kParkedCar, length, width, height, std::move(mover));
        }
        s += length + rng_.Uniform(1.5, 10.0);
      }
    }
  }
}

Points2 TrafficBuilder::SidewalkPoints(int arm, double side, double from, double to) const {
  const double offset = side * (net_.arms[arm].RoadHalfWidth() + kSidewalkOffset);
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / 2.0)));
  Points2 points;
  for (int i = 0; i <= n; ++i)
    points.push_back(net_.ArmPoint(arm, from + (to - from) * i / n, offset));
  return points;
}

void TrafficBuilder::SpawnPedestrians() {
  const int count = rng_.UniformInt(config_.max_pedestrians / 3, config_.max_pedestrians);
  const double mid = -(kCrosswalkOuter + kCrosswalkInner) / 2;
  for (int i = 0; i < count; ++i) {
    const int arm = rng_.UniformInt(0, static_cast<int>(net_.arms.size()) - 1);
    const double side = rng_.Bernoulli(0.5) ? 1.0 : -1.0;
    const double u = rng_.Uniform();
    Mover mover;
    mover.lateral_sigma = 0.15;
    if (u < 0.45 && net_.junction) {
      Points2 approach = SidewalkPoints(arm, side, 40.0, mid);
      mover.curb_s = Path(approach).Length();
      Points2 away = SidewalkPoints(arm, -side, mid, 40.0);
      approach.insert(approach.end(), away.begin(), away.end());
      mover.route = Path(approach);
      mover.crosswalk_arm = arm;
      mover.v0 = rng_.Uniform(1.0, 1.6);
      mover.s = std::max(0.0, mover.curb_s - mover.v0 * rng_.Uniform(0.0, 14.0));
    } else if (u < 0.8) {
      Points2 points = SidewalkPoints(arm, side, mid, net_.arms[arm].length * 0.6);
      if (rng_.Bernoulli(0.5)) std::reverse(points.begin(), points.end());
      mover.route = Path(points);
      mover.v0 = rng_.Uniform(1.0, 1.6);
      mover.s = rng_.Uniform(0.0, mover.route.Length());
    } else {
      const double heading = rng_.Uniform(-kPi, kPi);
      const Eigen::Vector2d p =
          net_.ArmPoint(arm, rng_.Uniform(mid, 50.0),
                        side * (net_.arms[arm].RoadHalfWidth() + rng_.Uniform(0.8, 3.0)));
      mover.route = Path(Points2{p, p + Unit(heading)});
      mover.lateral_sigma = 0.05;
    }
    mover.v = mover.v0;
    double length, width, height;
    SizeFor(AgentKind::kPedestrian, length, width, height);
    AddAgent(AgentKind::kPedestrian, length, width, height, std::move(mover));
  }
}

void TrafficBuilder::SpawnStaticObjects() {
  const int count = rng_.UniformInt(0, config_.max_static_objects);
  for (int i = 0; i < count; ++i) {
    const int arm = rng_.UniformInt(0, static_cast<int>(net_.arms.size()) - 1);
    const double side = rng_.Bernoulli(0.5) ? 1.0 : -1.0;
    const double heading = rng_.Uniform(-kPi, kPi);
    const Eigen::Vector2d p =
        net_.ArmPoint(arm, rng_.Uniform(0.0, 70.0), side * (net_.arms[arm].RoadHalfWidth() + 0.6));
    Mover mover;
    mover.route = Path(Points2{p, p + Unit(heading)});
    double length, width, height;
    SizeFor(AgentKind::kStaticObject, length, width, height);
    AddAgent(AgentKind::kStaticObject, length, width, height, std::move(mover));
  }
}

Pose TrafficBuilder::PoseOf(const Mover& mover) const {
  const double heading = mover.route.HeadingAt(mover.s);
  const Eigen::Vector2d direction(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d normal(-direction.y(), direction.x());
  return {mover.route.PointAt(mover.s) + mover.lateral * normal, heading, direction};
}

double TrafficBuilder::LeaderGap(int index, const std::vector<Pose>& poses,
                                 double& leader_speed) const {
  const Pose& self = poses[index];
  const SimulatedAgent& me = traffic_.agents[index];
  const double c = self.direction.x();
  const double s = self.direction.y();
  double best = kInfinity;
  leader_speed = 0.0;
  for (int j = 0; j < static_cast<int>(poses.size()); ++j) {
    if (j == index) continue;
    const Eigen::Vector2d d = poses[j].position - self.position;
    if (std::abs(d.x()) > 60.0 || std::abs(d.y()) > 60.0) continue;
    const double along = c * d.x() + s * d.y();
    const double across = -s * d.x() + c * d.y();
    if (along <= 0.0) continue;
    const SimulatedAgent& other = traffic_.agents[j];
    const Eigen::Vector2d& u = poses[j].direction;
    const double alignment = c * u.x() + s * u.y();
    const double skew = std::abs(c * u.y() - s * u.x());
    // Half extents of the other box along and across this agent's heading.
    const double other_along = std::abs(alignment) * other.length / 2 + skew * other.width / 2;
    const double other_across = skew * other.length / 2 + std::abs(alignment) * other.width / 2;
    if (std::abs(across) > me.width / 2 + other_across + 0.5) continue;
    if (other.kind != AgentKind::kPedestrian && alignment < -0.5) continue;
    const double gap = along - me.length / 2 - other_along;
    if (gap < best) {
      best = gap;
      leader_speed = movers_[j].v * (other.kind == AgentKind::kPedestrian ? 0.0 : alignment);
    }
  }
  return best;
}

void TrafficBuilder::StepMover(int index, const std::vector<Pose>& poses, double t) {
  Mover& m = movers_[index];
  const double dt = config_.dt;
  if (m.lateral_sigma > 0.0) {
    constexpr double kTau = 3.0;
    m.lateral +=
        -m.lateral / kTau * dt + m.lateral_sigma * std::sqrt(2.0 * dt / kTau) * rng_.Normal();
  }
  if (!m.idm) {
    if (m.curb_s >= 0.0 && !m.crossing && m.s + m.v0 * dt >= m.curb_s) {
      if (traffic_.signals.LightAt(m.crosswalk_arm, t) == Light::kRed) {
        m.crossing = true;
      } else {
        m.s = m.curb_s;
        m.v = 0.0;
        return;
      }
    }
    m.v = m.v0;
    m.s += m.v * dt;
    return;
  }
  // Desired speed, reduced ahead of curves.
  double desired = m.v0;
  const int cell = static_cast<int>(std::floor(m.s));
  if (cell >= 0 && cell < static_cast<int>(m.curve_speed.size())) {
    desired = std::min(desired, m.curve_speed[cell]);
  }
  desired = std::max(desired, 0.5);
  double leader_speed = 0.0;
  double gap = LeaderGap(index, poses, leader_speed);
  const double half_length = traffic_.agents[index].length / 2;
  if (m.stop_s >= 0.0 && m.s + half_length < m.stop_s) {
    Light light = traffic_.signals.LightAt(m.stop_arm, t);
    // Vehicles of another arm still clearing the junction hold a green light back.
    for (int arm = 0; arm < static_cast<int>(junction_users_.size()); ++arm) {
      if (arm != m.stop_arm && junction_users_[arm] > 0 && light == Light::kGreen) {
        light = Light::kYellow;
      }
    }
    const double distance = m.stop_s - m.s - half_length;
    const double needed = m.v * m.v / (2.0 * std::max(distance, 0.01));
    const bool stop = (light == Light::kYellow && needed <= kYellowStopDeceleration) ||
                      (light == Light::kRed && needed <= kRedStopDeceleration);
    if (stop && distance < gap) {
      gap = distance;
      leader_speed = 0.0;
    }
  }
  double acceleration = m.accel * (1.0 - std::pow(m.v / desired, 4));
  if (std::isfinite(gap)) {
    const double dynamic =
        m.v * m.headway + m.v * (m.v - leader_speed) / (2 * std::sqrt(m.accel * m.brake));
    const double wanted = m.min_gap + std::max(0.0, dynamic);
    const double ratio = wanted / std::max(gap, 0.1);
    acceleration -= m.accel * ratio * ratio;
  }
  acceleration = std::clamp(acceleration, -kMaxDeceleration, m.accel);
  const double v_next = std::max(0.0, m.v + acceleration * dt);
  m.s += 0.5 * (m.v + v_next) * dt;
  m.v = v_next;
}

void TrafficBuilder::Simulate() {
  const int total = kWarmupSteps + config_.num_steps;
  for (SimulatedAgent& agent : traffic_.agents) agent.samples.reserve(config_.num_steps);
  std::vector<Pose> poses(movers_.size());
  for (int step = 0; step < total; ++step) {
    const double t = (step - kWarmupSteps) * config_.dt;
    junction_users_.assign(net_.arms.size(), 0);
    for (size_t i = 0; i < movers_.size(); ++i) {
      const Mover& m = movers_[i];
      poses[i] = PoseOf(m);
      const double half = traffic_.agents[i].length / 2;
      if (m.stop_s >= 0.0 && m.s + half > m.stop_s && m.s - half < m.junction_end) {
        ++junction_users_[m.stop_arm];
      }
    }
    if (step >= kWarmupSteps) {
      for (size_t i = 0; i < movers_.size(); ++i) {
        traffic_.agents[i].samples.push_back({poses[i].position, poses[i].heading, movers_[i].v});
      }
    }
    if (step + 1 == total) break;
    for (size_t i = 0; i < movers_.size(); ++i) StepMover(static_cast<int>(i), poses, t);
  }
}

Traffic TrafficBuilder::Build() {
  if (net_.junction) traffic_.signals = SignalPlan(static_cast<int>(net_.arms.size()), rng_);
  SpawnEgo();
  SpawnCyclists();
  SpawnVehicles();
  SpawnParked();
  SpawnPedestrians();
  SpawnStaticObjects();
  Simulate();
  return std::move(traffic_);
}

}  // namespace

Traffic SimulateTraffic(const RoadNetwork& network, const DomainConfig& config, Rng& rng) {
  return TrafficBuilder(network, config, rng).Build();
}

}  // namespace trajbench::synthetic
