#include "datasets/waymo/scenario_conversion.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/wire_enum.h"

namespace trajbench::waymo {
namespace {

using google::protobuf::RepeatedPtrField;

absl::Status Invalid(const Scenario& scenario, const std::string& what) {
  return absl::InvalidArgumentError(
      absl::StrCat("WO scenario '", scenario.scenario_id(), "': ", what));
}

scene::AgentType AgentTypeFromWire(int32_t object_type) {
  switch (object_type) {
    case Track::TYPE_VEHICLE:
      return scene::AgentType::kVehicle;
    case Track::TYPE_PEDESTRIAN:
      return scene::AgentType::kPedestrian;
    case Track::TYPE_CYCLIST:
      return scene::AgentType::kCyclist;
    case Track::TYPE_OTHER:
      return scene::AgentType::kOther;
    default:
      return scene::AgentType::kUnknown;
  }
}

std::string NativeTypeName(int32_t object_type) {
  if (Track::ObjectType_IsValid(object_type)) {
    return Track::ObjectType_Name(static_cast<Track::ObjectType>(object_type));
  }
  return absl::StrCat(object_type);
}

scene::MapElementType LaneElementType(scene::WoLaneType type) {
  switch (type) {
    case scene::WoLaneType::kFreeway:
    case scene::WoLaneType::kSurfaceStreet:
      return scene::MapElementType::kVehicleLane;
    case scene::WoLaneType::kBikeLane:
      return scene::MapElementType::kBikeLane;
    default:
      return scene::MapElementType::kUnknown;
  }
}

Eigen::Vector3d PointFromProto(const MapPoint& point) {
  return Eigen::Vector3d(point.x(), point.y(), point.z());
}

scene::MapPoints PointsFromProto(const RepeatedPtrField<MapPoint>& points) {
  scene::MapPoints result;
  result.reserve(points.size());
  for (const MapPoint& point : points) result.push_back(PointFromProto(point));
  return result;
}

scene::RawState StateFromProto(const ObjectState& state) {
  scene::RawState result;
  result.valid = state.valid();
  result.x = state.center_x();
  result.y = state.center_y();
  result.z = state.center_z();
  result.heading = state.heading();
  result.vx = state.velocity_x();
  result.vy = state.velocity_y();
  result.length = state.length();
  result.width = state.width();
  result.height = state.height();
  return result;
}

std::vector<scene::RawBoundarySegment> BoundariesFromProto(
    const RepeatedPtrField<BoundarySegment>& segments) {
  std::vector<scene::RawBoundarySegment> result;
  result.reserve(segments.size());
  for (const BoundarySegment& segment : segments) {
    scene::RawBoundarySegment& out = result.emplace_back();
    out.lane_start_index = segment.lane_start_index();
    out.lane_end_index = segment.lane_end_index();
    out.boundary_feature_id = segment.boundary_feature_id();
    out.boundary_type = static_cast<scene::WoRoadLineType>(
        WireEnumValue(segment, BoundarySegment::kBoundaryTypeFieldNumber,
                      segment.has_boundary_type(), segment.boundary_type()));
  }
  return result;
}

std::vector<scene::RawLaneNeighbor> NeighborsFromProto(
    const RepeatedPtrField<LaneNeighbor>& neighbors) {
  std::vector<scene::RawLaneNeighbor> result;
  result.reserve(neighbors.size());
  for (const LaneNeighbor& neighbor : neighbors) {
    scene::RawLaneNeighbor& out = result.emplace_back();
    out.feature_id = neighbor.feature_id();
    out.self_start_index = neighbor.self_start_index();
    out.self_end_index = neighbor.self_end_index();
    out.neighbor_start_index = neighbor.neighbor_start_index();
    out.neighbor_end_index = neighbor.neighbor_end_index();
    out.boundaries = BoundariesFromProto(neighbor.boundaries());
  }
  return result;
}

scene::RawLane LaneFromProto(int64_t id, const LaneCenter& lane) {
  scene::RawLane out;
  out.id = id;
  out.wo_type = static_cast<scene::WoLaneType>(
      WireEnumValue(lane, LaneCenter::kTypeFieldNumber, lane.has_type(), lane.type()));
  out.type = LaneElementType(out.wo_type);
  out.centerline = PointsFromProto(lane.polyline());
  out.centerline_source = scene::CenterlineSource::kStored;
  out.left_boundaries = BoundariesFromProto(lane.left_boundaries());
  out.right_boundaries = BoundariesFromProto(lane.right_boundaries());
  if (lane.has_speed_limit_mph()) {
    out.speed_limit = lane.speed_limit_mph() * scene::kMetersPerSecondPerMph;
  }
  out.interpolating = lane.interpolating();
  out.predecessors.assign(lane.entry_lanes().begin(), lane.entry_lanes().end());
  out.successors.assign(lane.exit_lanes().begin(), lane.exit_lanes().end());
  out.left_neighbors = NeighborsFromProto(lane.left_neighbors());
  out.right_neighbors = NeighborsFromProto(lane.right_neighbors());
  return out;
}

absl::Status AddMapFeature(const Scenario& scenario, int index, const MapFeature& feature,
                           scene::RawMap* map) {
  const int64_t id = feature.id();
  switch (feature.feature_data_case()) {
    case MapFeature::kLane:
      map->lanes.push_back(LaneFromProto(id, feature.lane()));
      return absl::OkStatus();
    case MapFeature::kRoadLine: {
      const RoadLine& line = feature.road_line();
      scene::RawRoadLine& out = map->road_lines.emplace_back();
      out.id = id;
      out.type = static_cast<scene::WoRoadLineType>(
          WireEnumValue(line, RoadLine::kTypeFieldNumber, line.has_type(), line.type()));
      out.polyline = PointsFromProto(line.polyline());
      return absl::OkStatus();
    }
    case MapFeature::kRoadEdge: {
      const RoadEdge& edge = feature.road_edge();
      scene::RawRoadEdge& out = map->road_edges.emplace_back();
      out.id = id;
      out.type = static_cast<scene::WoRoadEdgeType>(
          WireEnumValue(edge, RoadEdge::kTypeFieldNumber, edge.has_type(), edge.type()));
      out.polyline = PointsFromProto(edge.polyline());
      return absl::OkStatus();
    }
    case MapFeature::kStopSign: {
      const StopSign& sign = feature.stop_sign();
      scene::RawStopSign& out = map->stop_signs.emplace_back();
      out.id = id;
      out.position = PointFromProto(sign.position());
      out.lanes.assign(sign.lane().begin(), sign.lane().end());
      return absl::OkStatus();
    }
    case MapFeature::kCrosswalk:
      map->crosswalks.push_back({id, PointsFromProto(feature.crosswalk().polygon())});
      return absl::OkStatus();
    case MapFeature::kSpeedBump:
      map->speed_bumps.push_back({id, PointsFromProto(feature.speed_bump().polygon())});
      return absl::OkStatus();
    case MapFeature::kDriveway:
      map->driveways.push_back({id, PointsFromProto(feature.driveway().polygon())});
      return absl::OkStatus();
    case MapFeature::FEATURE_DATA_NOT_SET:
      break;
  }
  return Invalid(scenario, absl::StrCat("map_features[", index, "] (id ", id,
                                        ") has no known kind (fields 3-5, 7-10)"));
}

absl::StatusOr<scene::RawTrack> TrackFromProto(const Scenario& scenario, int index,
                                               const Track& track) {
  if (!track.has_id()) return Invalid(scenario, absl::StrCat("tracks[", index, "] has no id"));
  if (track.states_size() != scenario.timestamps_seconds_size()) {
    return Invalid(
        scenario,
        absl::StrCat("tracks[", index, "] (id ", track.id(), ") has ", track.states_size(),
                     " states for ", scenario.timestamps_seconds_size(), " timestamps_seconds"));
  }
  scene::RawTrack out;
  out.native_id = absl::StrCat(track.id());
  out.numeric_id = track.id();
  const int32_t object_type = WireEnumValue(track, Track::kObjectTypeFieldNumber,
                                            track.has_object_type(), track.object_type());
  out.native_type = NativeTypeName(object_type);
  out.type = AgentTypeFromWire(object_type);
  out.states.reserve(track.states_size());
  for (const ObjectState& state : track.states()) out.states.push_back(StateFromProto(state));
  return out;
}

scene::RawDynamicMapState DynamicStateFromProto(const DynamicMapState& state) {
  scene::RawDynamicMapState out;
  out.lane_states.reserve(state.lane_states_size());
  for (const TrafficSignalLaneState& lane_state : state.lane_states()) {
    scene::RawSignalState& signal = out.lane_states.emplace_back();
    signal.lane = lane_state.lane();
    signal.state = static_cast<scene::TrafficSignalState>(
        WireEnumValue(lane_state, TrafficSignalLaneState::kStateFieldNumber, lane_state.has_state(),
                      lane_state.state()));
    if (lane_state.has_stop_point()) signal.stop_point = PointFromProto(lane_state.stop_point());
  }
  return out;
}

absl::Status CheckTrackIndex(const Scenario& scenario, const std::string& field, int index) {
  if (index >= 0 && index < scenario.tracks_size()) return absl::OkStatus();
  return Invalid(scenario, absl::StrCat(field, " ", index, " is not a track index (",
                                        scenario.tracks_size(), " tracks)"));
}

// ---- RawScene -> Scenario ----

void PointToProto(const Eigen::Vector3d& point, MapPoint* out) {
  out->set_x(point.x());
  out->set_y(point.y());
  out->set_z(point.z());
}

void PointsToProto(const scene::MapPoints& points, RepeatedPtrField<MapPoint>* out) {
  out->Reserve(static_cast<int>(points.size()));
  for (const Eigen::Vector3d& point : points) PointToProto(point, out->Add());
}

int32_t ObjectTypeFromRawTrack(const scene::RawTrack& track) {
  Track::ObjectType named = Track::TYPE_UNSET;
  if (Track::ObjectType_Parse(track.native_type, &named)) return named;
  int32_t number = 0;
  if (absl::SimpleAtoi(track.native_type, &number)) return number;
  switch (track.type) {
    case scene::AgentType::kVehicle:
    case scene::AgentType::kBus:
      return Track::TYPE_VEHICLE;
    case scene::AgentType::kPedestrian:
      return Track::TYPE_PEDESTRIAN;
    case scene::AgentType::kCyclist:
    case scene::AgentType::kMotorcyclist:
      return Track::TYPE_CYCLIST;
    case scene::AgentType::kOther:
    case scene::AgentType::kStatic:
      return Track::TYPE_OTHER;
    case scene::AgentType::kUnknown:
      break;
  }
  return Track::TYPE_UNSET;
}

void StateToProto(const scene::RawState& state, ObjectState* out) {
  out->set_center_x(state.x);
  out->set_center_y(state.y);
  out->set_center_z(state.z);
  out->set_length(static_cast<float>(state.length));
  out->set_width(static_cast<float>(state.width));
  out->set_height(static_cast<float>(state.height));
  out->set_heading(static_cast<float>(state.heading));
  out->set_velocity_x(static_cast<float>(state.vx));
  out->set_velocity_y(static_cast<float>(state.vy));
  out->set_valid(state.valid);
}

void BoundariesToProto(const std::vector<scene::RawBoundarySegment>& segments,
                       RepeatedPtrField<BoundarySegment>* out) {
  for (const scene::RawBoundarySegment& segment : segments) {
    BoundarySegment* proto = out->Add();
    proto->set_lane_start_index(segment.lane_start_index);
    proto->set_lane_end_index(segment.lane_end_index);
    proto->set_boundary_feature_id(segment.boundary_feature_id);
    SetWireEnumValue(
        proto, BoundarySegment::kBoundaryTypeFieldNumber,
        static_cast<int32_t>(segment.boundary_type), RoadLine::RoadLineType_IsValid,
        [proto](int32_t v) { proto->set_boundary_type(static_cast<RoadLine::RoadLineType>(v)); });
  }
}

void NeighborsToProto(const std::vector<scene::RawLaneNeighbor>& neighbors,
                      RepeatedPtrField<LaneNeighbor>* out) {
  for (const scene::RawLaneNeighbor& neighbor : neighbors) {
    LaneNeighbor* proto = out->Add();
    proto->set_feature_id(neighbor.feature_id);
    proto->set_self_start_index(neighbor.self_start_index);
    proto->set_self_end_index(neighbor.self_end_index);
    proto->set_neighbor_start_index(neighbor.neighbor_start_index);
    proto->set_neighbor_end_index(neighbor.neighbor_end_index);
    BoundariesToProto(neighbor.boundaries, proto->mutable_boundaries());
  }
}

void LaneToProto(const scene::RawLane& lane, LaneCenter* out) {
  if (lane.speed_limit.has_value()) {
    out->set_speed_limit_mph(*lane.speed_limit / scene::kMetersPerSecondPerMph);
  }
  SetWireEnumValue(out, LaneCenter::kTypeFieldNumber, static_cast<int32_t>(lane.wo_type),
                   LaneCenter::LaneType_IsValid,
                   [out](int32_t v) { out->set_type(static_cast<LaneCenter::LaneType>(v)); });
  out->set_interpolating(lane.interpolating);
  PointsToProto(lane.centerline, out->mutable_polyline());
  out->mutable_entry_lanes()->Add(lane.predecessors.begin(), lane.predecessors.end());
  out->mutable_exit_lanes()->Add(lane.successors.begin(), lane.successors.end());
  NeighborsToProto(lane.left_neighbors, out->mutable_left_neighbors());
  NeighborsToProto(lane.right_neighbors, out->mutable_right_neighbors());
  BoundariesToProto(lane.left_boundaries, out->mutable_left_boundaries());
  BoundariesToProto(lane.right_boundaries, out->mutable_right_boundaries());
}

void MapToProto(const scene::RawMap& map, Scenario* out) {
  for (const scene::RawLane& lane : map.lanes) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(lane.id);
    LaneToProto(lane, feature->mutable_lane());
  }
  for (const scene::RawRoadLine& line : map.road_lines) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(line.id);
    RoadLine* proto = feature->mutable_road_line();
    SetWireEnumValue(proto, RoadLine::kTypeFieldNumber, static_cast<int32_t>(line.type),
                     RoadLine::RoadLineType_IsValid, [proto](int32_t v) {
                       proto->set_type(static_cast<RoadLine::RoadLineType>(v));
                     });
    PointsToProto(line.polyline, proto->mutable_polyline());
  }
  for (const scene::RawRoadEdge& edge : map.road_edges) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(edge.id);
    RoadEdge* proto = feature->mutable_road_edge();
    SetWireEnumValue(proto, RoadEdge::kTypeFieldNumber, static_cast<int32_t>(edge.type),
                     RoadEdge::RoadEdgeType_IsValid, [proto](int32_t v) {
                       proto->set_type(static_cast<RoadEdge::RoadEdgeType>(v));
                     });
    PointsToProto(edge.polyline, proto->mutable_polyline());
  }
  for (const scene::RawStopSign& sign : map.stop_signs) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(sign.id);
    StopSign* proto = feature->mutable_stop_sign();
    proto->mutable_lane()->Add(sign.lanes.begin(), sign.lanes.end());
    PointToProto(sign.position, proto->mutable_position());
  }
  for (const scene::RawPolygon& crosswalk : map.crosswalks) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(crosswalk.id);
    PointsToProto(crosswalk.polygon, feature->mutable_crosswalk()->mutable_polygon());
  }
  for (const scene::RawPolygon& bump : map.speed_bumps) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(bump.id);
    PointsToProto(bump.polygon, feature->mutable_speed_bump()->mutable_polygon());
  }
  for (const scene::RawPolygon& driveway : map.driveways) {
    MapFeature* feature = out->add_map_features();
    feature->set_id(driveway.id);
    PointsToProto(driveway.polygon, feature->mutable_driveway()->mutable_polygon());
  }
}

}  // namespace

absl::StatusOr<scene::RawScene> RawSceneFromScenario(const Scenario& scenario) {
  if (scenario.scenario_id().empty()) {
    return absl::InvalidArgumentError("WO scenario has no scenario_id (field 5)");
  }
  if (scenario.timestamps_seconds_size() == 0) {
    return Invalid(scenario, "no timestamps_seconds (field 1)");
  }
  if (!scenario.has_current_time_index()) {
    return Invalid(scenario, "no current_time_index (field 10)");
  }
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = scenario.scenario_id();
  raw.timestamps_seconds.assign(scenario.timestamps_seconds().begin(),
                                scenario.timestamps_seconds().end());
  raw.current_step = scenario.current_time_index();

  raw.tracks.reserve(scenario.tracks_size());
  for (int i = 0; i < scenario.tracks_size(); ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(scene::RawTrack track,
                               TrackFromProto(scenario, i, scenario.tracks(i)));
    raw.tracks.push_back(std::move(track));
  }
  if (scenario.has_sdc_track_index()) {
    TRAJBENCH_RETURN_IF_ERROR(
        CheckTrackIndex(scenario, "sdc_track_index", scenario.sdc_track_index()));
    raw.ego_track_index = scenario.sdc_track_index();
  }
  for (int i = 0; i < scenario.tracks_to_predict_size(); ++i) {
    const RequiredPrediction& required = scenario.tracks_to_predict(i);
    TRAJBENCH_RETURN_IF_ERROR(CheckTrackIndex(
        scenario, absl::StrCat("tracks_to_predict[", i, "].track_index"), required.track_index()));
    raw.tracks_to_predict.push_back(
        {required.track_index(), static_cast<scene::WoDifficulty>(WireEnumValue(
                                     required, RequiredPrediction::kDifficultyFieldNumber,
                                     required.has_difficulty(), required.difficulty()))});
  }
  raw.objects_of_interest.assign(scenario.objects_of_interest().begin(),
                                 scenario.objects_of_interest().end());

  for (int i = 0; i < scenario.map_features_size(); ++i) {
    TRAJBENCH_RETURN_IF_ERROR(AddMapFeature(scenario, i, scenario.map_features(i), &raw.map));
  }
  raw.dynamic_map_states.reserve(scenario.dynamic_map_states_size());
  for (const DynamicMapState& state : scenario.dynamic_map_states()) {
    raw.dynamic_map_states.push_back(DynamicStateFromProto(state));
  }
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateRawScene(raw));
  return raw;
}

Scenario ScenarioFromRawScene(const scene::RawScene& raw) {
  Scenario scenario;
  scenario.set_scenario_id(raw.scenario_id);
  scenario.mutable_timestamps_seconds()->Add(raw.timestamps_seconds.begin(),
                                             raw.timestamps_seconds.end());
  scenario.set_current_time_index(raw.current_step);
  for (const scene::RawTrack& track : raw.tracks) {
    Track* proto = scenario.add_tracks();
    proto->set_id(static_cast<int32_t>(track.numeric_id));
    SetWireEnumValue(proto, Track::kObjectTypeFieldNumber, ObjectTypeFromRawTrack(track),
                     Track::ObjectType_IsValid, [proto](int32_t v) {
                       proto->set_object_type(static_cast<Track::ObjectType>(v));
                     });
    proto->mutable_states()->Reserve(static_cast<int>(track.states.size()));
    for (const scene::RawState& state : track.states) StateToProto(state, proto->add_states());
  }
  if (raw.ego_track_index >= 0) scenario.set_sdc_track_index(raw.ego_track_index);
  for (const scene::RawRequiredPrediction& required : raw.tracks_to_predict) {
    RequiredPrediction* proto = scenario.add_tracks_to_predict();
    proto->set_track_index(required.track_index);
    SetWireEnumValue(proto, RequiredPrediction::kDifficultyFieldNumber,
                     static_cast<int32_t>(required.difficulty),
                     RequiredPrediction::DifficultyLevel_IsValid, [proto](int32_t v) {
                       proto->set_difficulty(static_cast<RequiredPrediction::DifficultyLevel>(v));
                     });
  }
  for (const int64_t id : raw.objects_of_interest) {
    scenario.add_objects_of_interest(static_cast<int32_t>(id));
  }
  MapToProto(raw.map, &scenario);
  for (const scene::RawDynamicMapState& state : raw.dynamic_map_states) {
    DynamicMapState* proto = scenario.add_dynamic_map_states();
    for (const scene::RawSignalState& signal : state.lane_states) {
      TrafficSignalLaneState* lane_state = proto->add_lane_states();
      lane_state->set_lane(signal.lane);
      SetWireEnumValue(lane_state, TrafficSignalLaneState::kStateFieldNumber,
                       static_cast<int32_t>(signal.state), TrafficSignalLaneState::State_IsValid,
                       [lane_state](int32_t v) {
                         lane_state->set_state(static_cast<TrafficSignalLaneState::State>(v));
                       });
      if (signal.stop_point.has_value()) {
        PointToProto(*signal.stop_point, lane_state->mutable_stop_point());
      }
    }
  }
  return scenario;
}

}  // namespace trajbench::waymo
