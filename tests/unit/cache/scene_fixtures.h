// Test helper: small hand-built scenes for the cache tests.
//
// FullScene() populates every field of Scene: two dataset-native types, partly valid histories
// and futures (invalid steps hold NaN, which the cache does not store), history curves on some
// agents, a protocol map and all three evaluation-map lists with A2-style centimetre points and
// cubic pieces, and traffic lights with and without stop points (one state outside the listed
// values). Its doubles include -0.0, a subnormal, float32 values and full-precision doubles.
// MinimalScene() has one agent, no map, no traffic lights and no curves.
#ifndef TRAJBENCH_TESTS_UNIT_CACHE_SCENE_FIXTURES_H_
#define TRAJBENCH_TESTS_UNIT_CACHE_SCENE_FIXTURES_H_

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "datasets/scene/scene.h"

namespace trajbench::cache::testing {

inline constexpr int kFixtureHistory = 4;
inline constexpr int kFixtureFuture = 3;

inline scene::MapElement Element(int64_t id, scene::MapElementType type,
                                 std::vector<Eigen::Vector2d> points, int num_pieces) {
  scene::MapElement element;
  element.id = id;
  element.type = type;
  element.polyline = scene::Polyline(std::move(points));
  for (int p = 0; p < num_pieces; ++p) {
    scene::BernsteinPiece piece;
    piece.control_points = scene::ControlPoints(scene::kMapPieceDegree + 1, 2);
    for (int r = 0; r <= scene::kMapPieceDegree; ++r) {
      piece.control_points(r, 0) = -433.1 + 0.25 * r + p;
      piece.control_points(r, 1) = 1355.72 - 0.125 * r;
    }
    piece.s0 = 2.5 * p;
    piece.s1 = 2.5 * (p + 1);
    element.pieces.push_back(piece);
  }
  return element;
}

inline scene::AgentHistory FixtureHistory(int64_t id, scene::AgentType type, double x0,
                                          bool with_curve) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  scene::AgentHistory agent;
  agent.id = id;
  agent.native_id = "track-" + std::to_string(id);
  agent.type = type;
  agent.positions = scene::StepPoints::Constant(kFixtureHistory, 2, nan);
  agent.velocities = scene::StepPoints::Constant(kFixtureHistory, 2, nan);
  agent.headings = Eigen::VectorXd::Constant(kFixtureHistory, nan);
  agent.valid = scene::StepMask::Constant(kFixtureHistory, true);
  agent.valid[0] = false;
  for (int t = 1; t < kFixtureHistory; ++t) {
    agent.positions(t, 0) = x0 + t / 3.0;
    agent.positions(t, 1) = static_cast<double>(static_cast<float>(-6685.171875 + 0.1 * t));
    agent.velocities(t, 0) = t == 1 ? -0.0 : 3.5;
    agent.velocities(t, 1) = t == 2 ? std::numeric_limits<double>::denorm_min() : -1.25;
    agent.headings[t] = M_PI / (t + 1);
  }
  if (with_curve) {
    agent.history_curve.control_points = scene::ControlPoints(scene::kHistoryCurveDegree + 1, 2);
    for (int r = 0; r <= scene::kHistoryCurveDegree; ++r) {
      agent.history_curve.control_points(r, 0) = x0 + std::sqrt(2.0) * r;
      agent.history_curve.control_points(r, 1) = std::exp(0.1 * r);
    }
    agent.history_curve.s0 = -0.1 * (kFixtureHistory - 1);
    agent.history_curve.s1 = 0.0;
  }
  return agent;
}

inline scene::AgentFuture FixtureFuture(double x0, double length) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  scene::AgentFuture future;
  future.positions = scene::StepPoints::Constant(kFixtureFuture, 2, nan);
  future.velocities = scene::StepPoints::Constant(kFixtureFuture, 2, nan);
  future.headings = Eigen::VectorXd::Constant(kFixtureFuture, nan);
  future.valid = scene::StepMask::Constant(kFixtureFuture, true);
  future.valid[kFixtureFuture - 1] = false;
  for (int t = 0; t < kFixtureFuture - 1; ++t) {
    future.positions(t, 0) = x0 + 0.7 * (t + 1);
    future.positions(t, 1) = 1e6 + t / 7.0;
    future.velocities(t, 0) = 7.0;
    future.velocities(t, 1) = -1.0 / 9.0;
    future.headings[t] = -M_PI + 1e-3 * t;
  }
  future.length = length;
  future.width = static_cast<double>(2.1f);
  future.height = 1.0 / 3.0;
  return future;
}

inline scene::Scene FullScene(const std::string& id = "full-scene") {
  using scene::MapElementType;
  scene::Scene scene;
  scene::SceneInput& input = scene.input;
  input.scene_id = id;
  input.source = scene::DatasetId::kWaymo;
  input.dt = 0.1;
  input.current_step = 10;
  input.num_history_steps = kFixtureHistory;
  input.agents = {FixtureHistory(101, scene::AgentType::kVehicle, -7792.00341796875, true),
                  FixtureHistory(-7, scene::AgentType::kPedestrian, 12.5, false),
                  FixtureHistory(1LL << 40, scene::AgentType::kStatic, 0.0, true)};
  input.target_agents = {2, 0};
  input.map = {
      Element(11055391, MapElementType::kVehicleLane,
              {{-433.1, 1355.72}, {-432.08, 1369.91}, {-431.25, 1380.85}}, 2),
      Element(-3, MapElementType::kCrosswalk, {{1.5, 2.5}, {3.0, 4.0}}, 0),
      Element(42, MapElementType::kBikeLane, {{100.001, -0.002}}, 1),
  };
  scene::SceneTruth& truth = scene.truth;
  truth.num_future_steps = kFixtureFuture;
  truth.agents = {FixtureFuture(-7792.0, static_cast<double>(4.5f)), FixtureFuture(12.5, 0.0),
                  FixtureFuture(0.0, 1.0 / 7.0)};
  truth.evaluated_agents = {0, 1, 2};
  truth.map.road_edges = {Element(7, MapElementType::kRoadEdge, {{0.0, 0.0}, {10.0, 0.01}}, 0)};
  truth.map.drivable_area_boundaries = {
      Element(8, MapElementType::kDrivableAreaBoundary,
              {{0.0, 0.0}, {5.0, 0.0}, {5.0, 5.0}, {0.0, 5.0}}, 0),
      Element(9, MapElementType::kDrivableAreaBoundary, {}, 0)};
  truth.map.signal_lanes = {
      Element(11055391, MapElementType::kVehicleLane, {{-433.1, 1355.72}, {-432.08, 1369.91}}, 1)};
  for (int t = 0; t < kFixtureHistory + kFixtureFuture; ++t) {
    std::vector<scene::TrafficLightState> lights;
    scene::TrafficLightState stop;
    stop.lane_id = 11055391;
    stop.state = t < 3 ? scene::TrafficSignalState::kGo : scene::TrafficSignalState::kStop;
    stop.stop_point = Eigen::Vector2d(-431.25 + 1.0 / 3.0, 1380.85);
    lights.push_back(stop);
    if (t % 2 == 0) {
      scene::TrafficLightState odd;
      odd.lane_id = -5;
      odd.state = static_cast<scene::TrafficSignalState>(42);
      lights.push_back(odd);
    }
    truth.map.traffic_lights.push_back(lights);
  }
  return scene;
}

inline scene::Scene MinimalScene(const std::string& id = "minimal-scene") {
  scene::Scene scene;
  scene.input.scene_id = id;
  scene.input.source = scene::DatasetId::kArgoverse2;
  scene.input.dt = 0.1;
  scene.input.current_step = 0;
  scene.input.num_history_steps = 1;
  scene::AgentHistory agent;
  agent.id = 0;
  agent.type = scene::AgentType::kCyclist;
  agent.positions = scene::StepPoints::Constant(1, 2, 2.0);
  agent.velocities = scene::StepPoints::Zero(1, 2);
  agent.headings = Eigen::VectorXd::Zero(1);
  agent.valid = scene::StepMask::Constant(1, true);
  scene.input.agents.push_back(agent);
  scene.truth.num_future_steps = 1;
  scene::AgentFuture future;
  future.positions = scene::StepPoints::Zero(1, 2);
  future.velocities = scene::StepPoints::Zero(1, 2);
  future.headings = Eigen::VectorXd::Zero(1);
  future.valid = scene::StepMask::Constant(1, false);
  scene.truth.agents.push_back(future);
  return scene;
}

}  // namespace trajbench::cache::testing

#endif  // TRAJBENCH_TESTS_UNIT_CACHE_SCENE_FIXTURES_H_
