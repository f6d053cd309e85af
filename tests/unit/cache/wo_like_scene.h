// Test and benchmark helper: a synthetic scene of Waymo Open size and value statistics, from a
// seeded PRNG (std::mt19937 with explicit distributions' parameters, so the same seed gives the
// same scene on every run of one build).
//
// 80 agents x 50 history steps (only the last 11 valid, as WO's 1.1 s of history) and 41 future
// steps (all valid; every fifth agent loses its last 10); near map coordinates (-7800, -6700)
// as the WO sample scenario. As WO stores them, centre x/y, velocities, headings and box sizes
// are float32 values; history curves (6 control points) are full-precision doubles. 300 map
// elements of 40 points at 0.5 m spacing along gentle arcs with 0.2 mm noise (the WO sample's
// second differences are below 0.3 mm for three quarters of its points), full-precision doubles,
// each with two cubic pieces; 40 road edges of 40 points; 16 traffic lights per step.
#ifndef TRAJBENCH_TESTS_UNIT_CACHE_WO_LIKE_SCENE_H_
#define TRAJBENCH_TESTS_UNIT_CACHE_WO_LIKE_SCENE_H_

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "datasets/scene/scene.h"

namespace trajbench::cache::testing {

inline constexpr int kWoAgents = 80;
inline constexpr int kWoHistory = 50;
inline constexpr int kWoValidHistory = 11;
inline constexpr int kWoFuture = 41;
inline constexpr int kWoMapElements = 300;
inline constexpr int kWoPointsPerElement = 40;

inline double AsFloat32(double value) { return static_cast<double>(static_cast<float>(value)); }

// An arc from `start` with `heading` and curvature `curvature`, `count` points `spacing` apart,
// each perturbed by N(0, noise^2) per coordinate.
inline std::vector<Eigen::Vector2d> Arc(Eigen::Vector2d start, double heading, double curvature,
                                        int count, double spacing, double noise,
                                        std::mt19937& rng) {
  std::normal_distribution<double> jitter(0.0, noise);
  std::vector<Eigen::Vector2d> points;
  Eigen::Vector2d p = start;
  for (int i = 0; i < count; ++i) {
    points.push_back(p + Eigen::Vector2d(jitter(rng), jitter(rng)));
    p += spacing * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    heading += curvature * spacing;
  }
  return points;
}

inline scene::MapElement ArcElement(int64_t id, scene::MapElementType type, int num_pieces,
                                    std::mt19937& rng) {
  std::uniform_real_distribution<double> place(-150.0, 150.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> bend(-0.02, 0.02);
  std::normal_distribution<double> fit_offset(0.0, 0.05);
  scene::MapElement element;
  element.id = id;
  element.type = type;
  element.polyline =
      scene::Polyline(Arc(Eigen::Vector2d(-7800.0 + place(rng), -6700.0 + place(rng)), angle(rng),
                          bend(rng), kWoPointsPerElement, 0.5, 2e-4, rng));
  const std::vector<Eigen::Vector2d>& points = element.polyline.points();
  const double length = element.polyline.Length();
  const int per_piece = num_pieces > 0 ? (kWoPointsPerElement - 1) / num_pieces : 0;
  for (int p = 0; p < num_pieces; ++p) {
    scene::BernsteinPiece piece;
    piece.control_points = scene::ControlPoints(scene::kMapPieceDegree + 1, 2);
    for (int r = 0; r <= scene::kMapPieceDegree; ++r) {
      const Eigen::Vector2d& anchor =
          points[p * per_piece + r * per_piece / scene::kMapPieceDegree];
      piece.control_points(r, 0) = anchor.x() + fit_offset(rng);
      piece.control_points(r, 1) = anchor.y() + fit_offset(rng);
    }
    piece.s0 = length * p / num_pieces;
    piece.s1 = length * (p + 1) / num_pieces;
    element.pieces.push_back(piece);
  }
  return element;
}

inline scene::Scene WoLikeScene(unsigned seed, const std::string& id = "wo-like") {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> place(-80.0, 80.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> speed(0.0, 15.0);
  std::uniform_real_distribution<double> yaw_rate(-0.2, 0.2);
  std::normal_distribution<double> position_noise(0.0, 0.02);
  std::normal_distribution<double> velocity_noise(0.0, 0.05);
  std::normal_distribution<double> heading_noise(0.0, 0.005);
  std::normal_distribution<double> curve_offset(0.0, 0.1);
  scene::Scene scene;
  scene::SceneInput& input = scene.input;
  scene::SceneTruth& truth = scene.truth;
  input.scene_id = id;
  input.source = scene::DatasetId::kWaymo;
  input.dt = 0.1;
  input.current_step = kWoHistory - 1;
  input.num_history_steps = kWoHistory;
  truth.num_future_steps = kWoFuture;
  const int total = kWoHistory + kWoFuture;
  for (int a = 0; a < kWoAgents; ++a) {
    scene::AgentHistory history;
    history.id = 1000 + 17 * a;
    history.native_id = std::to_string(history.id);
    history.type = a % 7 == 0 ? scene::AgentType::kPedestrian : scene::AgentType::kVehicle;
    history.positions = scene::StepPoints::Zero(kWoHistory, 2);
    history.velocities = scene::StepPoints::Zero(kWoHistory, 2);
    history.headings = Eigen::VectorXd::Zero(kWoHistory);
    history.valid = scene::StepMask::Constant(kWoHistory, false);
    scene::AgentFuture future;
    future.positions = scene::StepPoints::Zero(kWoFuture, 2);
    future.velocities = scene::StepPoints::Zero(kWoFuture, 2);
    future.headings = Eigen::VectorXd::Zero(kWoFuture);
    future.valid = scene::StepMask::Constant(kWoFuture, true);
    if (a % 5 == 0) future.valid.tail(10).setConstant(false);
    const double v = speed(rng);
    const double w = yaw_rate(rng);
    double heading = angle(rng);
    Eigen::Vector2d position(-7800.0 + place(rng), -6700.0 + place(rng));
    for (int step = 0; step < total; ++step) {
      const Eigen::Vector2d direction(std::cos(heading), std::sin(heading));
      const double x = AsFloat32(position.x() + position_noise(rng));
      const double y = AsFloat32(position.y() + position_noise(rng));
      const double vx = AsFloat32(v * direction.x() + velocity_noise(rng));
      const double vy = AsFloat32(v * direction.y() + velocity_noise(rng));
      const double h = AsFloat32(std::remainder(heading + heading_noise(rng), 2.0 * M_PI));
      if (step < kWoHistory) {
        if (step >= kWoHistory - kWoValidHistory) {
          history.valid[step] = true;
          history.positions.row(step) << x, y;
          history.velocities.row(step) << vx, vy;
          history.headings[step] = h;
        }
      } else {
        const int row = step - kWoHistory;
        future.positions.row(row) << x, y;
        future.velocities.row(row) << vx, vy;
        future.headings[row] = h;
      }
      position += 0.1 * v * direction;
      heading += 0.1 * w;
    }
    history.history_curve.control_points = scene::ControlPoints(scene::kHistoryCurveDegree + 1, 2);
    for (int r = 0; r <= scene::kHistoryCurveDegree; ++r) {
      const int step = kWoHistory - kWoValidHistory + 2 * r;
      history.history_curve.control_points(r, 0) = history.positions(step, 0) + curve_offset(rng);
      history.history_curve.control_points(r, 1) = history.positions(step, 1) + curve_offset(rng);
    }
    history.history_curve.s0 = -0.1 * (kWoValidHistory - 1);
    history.history_curve.s1 = 0.0;
    future.length = AsFloat32(a % 7 == 0 ? 0.8 : 4.5 + 0.01 * a);
    future.width = AsFloat32(a % 7 == 0 ? 0.8 : 2.0 + 0.003 * a);
    future.height = AsFloat32(1.6);
    input.agents.push_back(std::move(history));
    truth.agents.push_back(std::move(future));
  }
  input.target_agents = {0, 3, 5, 9, 12, 20, 33, 41};
  truth.evaluated_agents = input.target_agents;
  for (int e = 0; e < kWoMapElements; ++e) {
    const scene::MapElementType type =
        e % 10 == 0 ? scene::MapElementType::kCrosswalk : scene::MapElementType::kVehicleLane;
    input.map.push_back(ArcElement(5000 + e, type, 2, rng));
  }
  for (int e = 0; e < 40; ++e) {
    truth.map.road_edges.push_back(ArcElement(9000 + e, scene::MapElementType::kRoadEdge, 0, rng));
  }
  for (int step = 0; step < total; ++step) {
    std::vector<scene::TrafficLightState> lights;
    for (int l = 0; l < 16; ++l) {
      scene::TrafficLightState light;
      light.lane_id = 5000 + 3 * l;
      light.state = (step / 30 + l) % 2 == 0 ? scene::TrafficSignalState::kGo
                                             : scene::TrafficSignalState::kStop;
      const Eigen::Vector2d& end = input.map[3 * l].polyline.points().back();
      light.stop_point = end;
      lights.push_back(light);
    }
    truth.map.traffic_lights.push_back(std::move(lights));
  }
  return scene;
}

}  // namespace trajbench::cache::testing

#endif  // TRAJBENCH_TESTS_UNIT_CACHE_WO_LIKE_SCENE_H_
