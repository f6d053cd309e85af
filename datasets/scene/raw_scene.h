// RawScene: one scenario exactly as a dataset stores it (A2 scenario parquet + map JSON, or one WO
// Scenario proto), before any homogenization. Readers fill it, the homogenizer reads it; nothing
// in it is resampled, re-framed or filtered.
//
// Conventions:
// - Units are SI and angles radians (the dataset's own). The one conversion: WO speed limits are
//   stored in m/s (speed_limit_mph * kMetersPerSecondPerMph).
// - Map points are Eigen::Vector3d (x, y, z) in the dataset's map frame. A2 stored centerlines
//   have z = 0 (as in the file); A2 tracks have no z (0 here).
// - Per-step arrays (RawTrack::states, dynamic_map_states) have one entry per timestamp. A state
//   keeps whatever values the file holds even when it is invalid (WO writes invalid states, often
//   with only center_z; A2 has no row, which gives valid = false and zeros).
// - Box sizes: WO has them per state; A2 has none (length = width = height = 0).
// - Native codes that are numbers on the wire (WO enums, A2 object_category) are enums with the
//   wire numbering and a fixed underlying type: a reader stores the wire value with a static_cast
//   and values outside the list survive. Native strings (A2 types and mark types) are kept
//   verbatim. Fields marked "A2:" or "WO:" are filled by that dataset only and stay at their
//   defaults for the other.
// - The A2 column `observed` is not stored: it equals step <= current_step (a reader checks it).
// - WO map features are grouped by kind; their interleaving in Scenario.map_features is not kept.
//   WO camera and lidar fields (12, 13) are not kept.
#ifndef TRAJBENCH_DATASETS_SCENE_RAW_SCENE_H_
#define TRAJBENCH_DATASETS_SCENE_RAW_SCENE_H_

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/dataset_id.h"
#include "datasets/scene/map_type.h"
#include "datasets/scene/traffic_signal.h"

namespace trajbench::scene {

inline constexpr double kMetersPerSecondPerMph = 0.44704;

// A2 object_category.
enum class A2TrackCategory : int32_t {
  kTrackFragment = 0,
  kUnscoredTrack = 1,
  kScoredTrack = 2,
  kFocalTrack = 3,
};

// WO RequiredPrediction.DifficultyLevel.
enum class WoDifficulty : int32_t { kNone = 0, kLevel1 = 1, kLevel2 = 2 };

// WO LaneCenter.LaneType.
enum class WoLaneType : int32_t { kUndefined = 0, kFreeway = 1, kSurfaceStreet = 2, kBikeLane = 3 };

// WO RoadLine.RoadLineType (also the boundary_type of a lane's BoundarySegment).
enum class WoRoadLineType : int32_t {
  kUnknown = 0,
  kBrokenSingleWhite = 1,
  kSolidSingleWhite = 2,
  kSolidDoubleWhite = 3,
  kBrokenSingleYellow = 4,
  kBrokenDoubleYellow = 5,
  kSolidSingleYellow = 6,
  kSolidDoubleYellow = 7,
  kPassingDoubleYellow = 8,
};

// WO RoadEdge.RoadEdgeType.
enum class WoRoadEdgeType : int32_t { kUnknown = 0, kBoundary = 1, kMedian = 2 };

using MapPoints = std::vector<Eigen::Vector3d>;

// One time step of one track. Position = box centre; heading and velocity in the map frame.
struct RawState {
  bool valid = false;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double heading = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
};

struct RawTrack {
  // A2: track_id verbatim ("AV" for the ego vehicle). WO: Track.id in decimal.
  std::string native_id;
  // WO: Track.id. A2: track_id as a decimal integer, -1 when it is not one ("AV").
  int64_t numeric_id = -1;
  // A2: object_type verbatim ("vehicle", "riderless_bicycle", ...). WO: the Track.ObjectType
  // value name (TYPE_UNSET, TYPE_VEHICLE, TYPE_PEDESTRIAN, TYPE_CYCLIST, TYPE_OTHER), or the value
  // in decimal when it is none of these.
  std::string native_type;
  AgentType type = AgentType::kUnknown;
  // A2: object_category (constant per track in the files).
  std::optional<A2TrackCategory> a2_category;
  std::vector<RawState> states;
};

// WO RequiredPrediction.
struct RawRequiredPrediction {
  int track_index = 0;
  WoDifficulty difficulty = WoDifficulty::kNone;
};

// Where a lane centerline came from: read from the file (A2 motion-forecasting maps, every WO
// lane) or computed by the reader from the lane boundaries (the av2 rule, A2 maps without one).
enum class CenterlineSource { kStored, kDerivedFromBoundaries };

// WO BoundarySegment: the part [lane_start_index, lane_end_index] of the lane polyline bounded by
// the road line / road edge feature boundary_feature_id.
struct RawBoundarySegment {
  int32_t lane_start_index = 0;
  int32_t lane_end_index = 0;
  int64_t boundary_feature_id = 0;
  WoRoadLineType boundary_type = WoRoadLineType::kUnknown;
};

// A neighbouring lane. A2: left/right_neighbor_id, with the four indices -1 (not given) and no
// boundaries. WO: LaneNeighbor.
struct RawLaneNeighbor {
  int64_t feature_id = 0;
  int32_t self_start_index = -1;
  int32_t self_end_index = -1;
  int32_t neighbor_start_index = -1;
  int32_t neighbor_end_index = -1;
  std::vector<RawBoundarySegment> boundaries;
};

// A2 lane segment or WO LaneCenter.
struct RawLane {
  int64_t id = 0;
  // kVehicleLane / kBikeLane / kBusLane / kUnknown (mapping in map_type.h). For A2 this is the
  // native lane_type (VEHICLE / BIKE / BUS) without loss.
  MapElementType type = MapElementType::kUnknown;
  // WO: LaneCenter.type (freeway and surface street are both kVehicleLane above).
  WoLaneType wo_type = WoLaneType::kUndefined;
  MapPoints centerline;
  CenterlineSource centerline_source = CenterlineSource::kStored;
  // A2: left/right_lane_boundary and left/right_lane_mark_type verbatim ("DASHED_YELLOW", "NONE").
  MapPoints left_boundary;
  MapPoints right_boundary;
  std::string left_mark_type;
  std::string right_mark_type;
  // WO: left_boundaries / right_boundaries.
  std::vector<RawBoundarySegment> left_boundaries;
  std::vector<RawBoundarySegment> right_boundaries;
  // WO: speed_limit_mph in m/s, when the field is present.
  std::optional<double> speed_limit;
  // WO: interpolating.
  bool interpolating = false;
  // A2: is_intersection.
  bool is_intersection = false;
  // A2: predecessors / successors (they may name lanes absent from the local map). WO: entry_lanes
  // / exit_lanes.
  std::vector<int64_t> predecessors;
  std::vector<int64_t> successors;
  std::vector<RawLaneNeighbor> left_neighbors;
  std::vector<RawLaneNeighbor> right_neighbors;
};

// WO RoadLine.
struct RawRoadLine {
  int64_t id = 0;
  WoRoadLineType type = WoRoadLineType::kUnknown;
  MapPoints polyline;
};

// WO RoadEdge.
struct RawRoadEdge {
  int64_t id = 0;
  WoRoadEdgeType type = WoRoadEdgeType::kUnknown;
  MapPoints polyline;
};

// WO StopSign.
struct RawStopSign {
  int64_t id = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::vector<int64_t> lanes;
};

// A closed outline, first vertex not repeated: A2 pedestrian crossing (polygon = [edge1[0],
// edge1[1], edge2[1], edge2[0]], so both edges are recoverable), A2 drivable area (area_boundary),
// WO Crosswalk / SpeedBump / Driveway (polygon).
struct RawPolygon {
  int64_t id = 0;
  MapPoints polygon;
};

struct RawMap {
  std::vector<RawLane> lanes;
  std::vector<RawPolygon> crosswalks;
  std::vector<RawRoadEdge> road_edges;     // WO
  std::vector<RawRoadLine> road_lines;     // WO
  std::vector<RawStopSign> stop_signs;     // WO
  std::vector<RawPolygon> drivable_areas;  // A2
  std::vector<RawPolygon> speed_bumps;     // WO
  std::vector<RawPolygon> driveways;       // WO
};

// WO TrafficSignalLaneState.
struct RawSignalState {
  int64_t lane = 0;
  TrafficSignalState state = TrafficSignalState::kUnknown;
  std::optional<Eigen::Vector3d> stop_point;  // absent when the message has none
};

// WO DynamicMapState of one step.
struct RawDynamicMapState {
  std::vector<RawSignalState> lane_states;
};

// A2 scenario-level columns with no other home.
struct A2ScenarioInfo {
  double start_timestamp_ns = 0.0;      // start_timestamp, as stored (double, ns)
  double end_timestamp_ns = 0.0;        // end_timestamp
  std::optional<uint64_t> map_id;       // optional column
  std::optional<std::string> slice_id;  // optional column
};

struct RawScene {
  DatasetId dataset = DatasetId::kArgoverse2;
  std::string scenario_id;
  // A2: city. WO: empty (the Scenario has no map name).
  std::string map_name;
  // A2: linspace(start, end, num_timestamps) / 1e9. WO: timestamps_seconds.
  std::vector<double> timestamps_seconds;
  // The last observed step. A2: 49. WO: current_time_index.
  int current_step = 0;
  std::vector<RawTrack> tracks;
  // Indices into tracks, -1 when absent. Ego: A2 the "AV" track, WO sdc_track_index.
  int ego_track_index = -1;
  int focal_track_index = -1;  // A2: the focal_track_id track
  // WO: tracks_to_predict and objects_of_interest (track ids, not indices), in file order.
  std::vector<RawRequiredPrediction> tracks_to_predict;
  std::vector<int64_t> objects_of_interest;
  RawMap map;
  // WO: one entry per timestamp. A2: empty.
  std::vector<RawDynamicMapState> dynamic_map_states;
  A2ScenarioInfo a2;
};

// The tracks the dataset scores in its multi-agent task, in track order for A2 (category
// kScoredTrack or kFocalTrack) and in tracks_to_predict order for WO.
std::vector<int> ScoredTrackIndices(const RawScene& scene);

// Checks what a reader must guarantee: at least one timestamp, all finite and strictly
// increasing; current_step a valid step; one state per timestamp in every track; native ids
// unique; finite values in every valid state; every track index (ego, focal, tracks_to_predict) in
// range; dynamic_map_states empty or one per timestamp. The message names the scenario and the
// offending field, track and step.
absl::Status ValidateRawScene(const RawScene& scene);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_RAW_SCENE_H_
