// The homogenized scene: what the protocol (datasets/homogenize) makes of a RawScene for one task.
// It has two halves in separate types so that every signature shows which one it sees:
// - SceneInput: what a model may see (history, targets, protocol map, polynomial forms).
// - SceneTruth: what only the scorer may see (future, box sizes, evaluation map, evaluated agents).
// SceneTruth never crosses a process or network boundary towards a plugin or a client.
//
// Conventions:
// - Coordinates are the dataset's map frame (metres), headings radians, velocities m/s, time in
//   seconds relative to the current step (t = 0).
// - Agents are a vector of small structs, each holding its per-step arrays as Eigen columns (one
//   row per step). SceneTruth::agents[i] is the same agent as SceneInput::agents[i].
// - History row i (0 <= i < num_history_steps) is native step current_step - num_history_steps +
//   1 + i, at t = (i - num_history_steps + 1) dt; the last row is the current step. Future row j
//   (0 <= j < num_future_steps) is native step current_step + 1 + j, at t = (j + 1) dt.
// - Values at invalid steps are unspecified (readers keep what the file had); only valid steps
//   are checked and scored.
// - Polynomial forms are Bernstein control points (datasets/poly conventions): a BernsteinPiece
//   is poly::BernsteinCurve(control_points, s0, s1). History curves are over time (s in seconds,
//   degree 5: 6 rows); map pieces are over the arc length of the element's polyline (s in metres,
//   degree 3: 4 rows each, consecutive pieces covering the polyline).
#ifndef TRAJBENCH_DATASETS_SCENE_SCENE_H_
#define TRAJBENCH_DATASETS_SCENE_SCENE_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/dataset_id.h"
#include "datasets/scene/map_type.h"
#include "datasets/scene/polyline.h"
#include "datasets/scene/traffic_signal.h"

namespace trajbench::scene {

// One row per step: (x, y), or (vx, vy).
using StepPoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;
using StepMask = Eigen::Array<bool, Eigen::Dynamic, 1>;
// One row per control point; the same type as poly::ControlPoints.
using ControlPoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;

inline constexpr int kHistoryCurveDegree = 5;
inline constexpr int kMapPieceDegree = 3;

struct BernsteinPiece {
  ControlPoints control_points;  // (degree + 1) x 2
  double s0 = 0.0;
  double s1 = 1.0;
};

// A map element of the protocol or of the evaluation map.
struct MapElement {
  int64_t id = 0;  // the dataset's feature id
  MapElementType type = MapElementType::kUnknown;
  Polyline polyline;
  std::vector<BernsteinPiece> pieces;  // empty when not fitted (always empty in EvaluationMap)
};

struct AgentHistory {
  int64_t id = -1;        // RawTrack::numeric_id
  std::string native_id;  // RawTrack::native_id
  AgentType type = AgentType::kUnknown;
  StepPoints positions;      // num_history_steps x 2
  StepPoints velocities;     // num_history_steps x 2
  Eigen::VectorXd headings;  // num_history_steps
  StepMask valid;            // num_history_steps
  // Tracker output over t in [s0, s1] = [-(num_history_steps - 1) dt, 0] (the tracker may choose
  // another interval and says so in s0, s1); no rows when not computed.
  BernsteinPiece history_curve;
};

struct SceneInput {
  std::string scene_id;  // the scenario id
  DatasetId source = DatasetId::kArgoverse2;
  double dt = 0.1;
  int current_step = 0;  // native step index of t = 0
  int num_history_steps = 0;
  std::vector<AgentHistory> agents;
  std::vector<int> target_agents;  // indices into agents
  // Lane centerlines (kVehicleLane / kBikeLane / kBusLane) and crosswalks (kCrosswalk) as the
  // protocol keeps them.
  std::vector<MapElement> map;
};

struct AgentFuture {
  StepPoints positions;      // num_future_steps x 2
  StepPoints velocities;     // num_future_steps x 2
  Eigen::VectorXd headings;  // num_future_steps
  StepMask valid;            // num_future_steps
  // Box sizes used by the interaction and map metrics (WO: the current-step sizes; A2: per-type
  // defaults chosen by the protocol).
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
};

struct TrafficLightState {
  int64_t lane_id = 0;
  TrafficSignalState state = TrafficSignalState::kUnknown;
  std::optional<Eigen::Vector2d> stop_point;
};

struct EvaluationMap {
  std::vector<MapElement> road_edges;                // kRoadEdge
  std::vector<MapElement> drivable_area_boundaries;  // kDrivableAreaBoundary, closed outlines
  // Centerlines of the lanes the traffic-light check considers (WO: surface-street lanes).
  std::vector<MapElement> signal_lanes;
  // Empty (no signals in the dataset) or one entry per step: num_history_steps history steps then
  // num_future_steps future steps, as the rows above.
  std::vector<std::vector<TrafficLightState>> traffic_lights;
};

struct SceneTruth {
  int num_future_steps = 0;
  std::vector<AgentFuture> agents;    // parallel to SceneInput::agents
  std::vector<int> evaluated_agents;  // indices into agents
  EvaluationMap map;
};

struct Scene {
  SceneInput input;
  SceneTruth truth;
};

// Checks the shapes and indices a SceneInput promises: dt finite and > 0; num_history_steps >= 1
// and current_step >= num_history_steps - 1; per agent every array has num_history_steps rows,
// finite values at valid steps, a history curve with no rows or finite control points and
// s0 < s1; agent ids unique; target indices in range and unique; map pieces well formed.
absl::Status ValidateSceneInput(const SceneInput& input);

// ValidateSceneInput plus: truth.agents parallel to input.agents, num_future_steps >= 1, every
// future array has num_future_steps rows with finite values at valid steps, box sizes finite and
// >= 0, evaluated indices in range and unique, traffic_lights empty or one entry per step.
absl::Status ValidateScene(const Scene& scene);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_SCENE_H_
