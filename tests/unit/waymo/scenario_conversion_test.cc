#include "datasets/waymo/scenario_conversion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "tests/unit/waymo/raw_scene_equality.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

void SetPoint(double x, double y, double z, MapPoint* point) {
  point->set_x(x);
  point->set_y(y);
  point->set_z(z);
}

// A scenario of 3 steps with two tracks, one feature of every kind and signal states.
Scenario SmallScenario() {
  Scenario scenario;
  scenario.set_scenario_id("small");
  for (const double t : {0.0, 0.1, 0.2}) scenario.add_timestamps_seconds(t);
  scenario.set_current_time_index(1);

  Track* car = scenario.add_tracks();
  car->set_id(17);
  car->set_object_type(Track::TYPE_VEHICLE);
  for (int t = 0; t < 3; ++t) {
    ObjectState* state = car->add_states();
    state->set_center_x(100.0 + t);
    state->set_center_y(-50.0);
    state->set_center_z(1.5);
    state->set_length(4.5f);
    state->set_width(2.0f);
    state->set_height(1.25f);
    state->set_heading(0.5f);
    state->set_velocity_x(10.0f);
    state->set_velocity_y(-0.25f);
    state->set_valid(true);
  }
  Track* walker = scenario.add_tracks();
  walker->set_id(-3);
  walker->set_object_type(Track::TYPE_PEDESTRIAN);
  for (int t = 0; t < 3; ++t) {
    ObjectState* state = walker->add_states();
    if (t == 0) {
      state->set_center_z(-1.0);  // an invalid state carrying only center_z
      state->set_valid(false);
    } else {
      state->set_center_x(5.0);
      state->set_center_y(6.0);
      state->set_valid(true);
    }
  }
  scenario.set_sdc_track_index(0);
  scenario.add_objects_of_interest(17);
  scenario.add_objects_of_interest(-3);
  RequiredPrediction* required = scenario.add_tracks_to_predict();
  required->set_track_index(1);
  required->set_difficulty(RequiredPrediction::LEVEL_2);

  MapFeature* lane_feature = scenario.add_map_features();
  lane_feature->set_id(1000);
  LaneCenter* lane = lane_feature->mutable_lane();
  lane->set_speed_limit_mph(25.0);
  lane->set_type(LaneCenter::TYPE_SURFACE_STREET);
  lane->set_interpolating(true);
  SetPoint(0, 0, 0, lane->add_polyline());
  SetPoint(10, 0, 0.5, lane->add_polyline());
  lane->add_entry_lanes(999);
  lane->add_exit_lanes(1001);
  lane->add_exit_lanes(1002);
  LaneNeighbor* neighbor = lane->add_left_neighbors();
  neighbor->set_feature_id(1003);
  neighbor->set_self_start_index(0);
  neighbor->set_self_end_index(1);
  neighbor->set_neighbor_start_index(2);
  neighbor->set_neighbor_end_index(3);
  BoundarySegment* between = neighbor->add_boundaries();
  between->set_lane_start_index(0);
  between->set_lane_end_index(1);
  between->set_boundary_feature_id(2000);
  between->set_boundary_type(RoadLine::TYPE_BROKEN_SINGLE_WHITE);
  BoundarySegment* right = lane->add_right_boundaries();
  right->set_lane_start_index(0);
  right->set_lane_end_index(1);
  right->set_boundary_feature_id(3000);
  right->set_boundary_type(RoadLine::TYPE_UNKNOWN);

  MapFeature* line_feature = scenario.add_map_features();
  line_feature->set_id(2000);
  line_feature->mutable_road_line()->set_type(RoadLine::TYPE_SOLID_DOUBLE_YELLOW);
  SetPoint(0, 2, 0, line_feature->mutable_road_line()->add_polyline());
  SetPoint(10, 2, 0, line_feature->mutable_road_line()->add_polyline());

  MapFeature* edge_feature = scenario.add_map_features();
  edge_feature->set_id(3000);
  edge_feature->mutable_road_edge()->set_type(RoadEdge::TYPE_ROAD_EDGE_MEDIAN);
  SetPoint(0, -2, 0, edge_feature->mutable_road_edge()->add_polyline());

  MapFeature* sign_feature = scenario.add_map_features();
  sign_feature->set_id(4000);
  sign_feature->mutable_stop_sign()->add_lane(1000);
  sign_feature->mutable_stop_sign()->add_lane(1001);
  SetPoint(9, -1, 0.25, sign_feature->mutable_stop_sign()->mutable_position());

  MapFeature* crosswalk_feature = scenario.add_map_features();
  crosswalk_feature->set_id(5000);
  for (int i = 0; i < 4; ++i) {
    SetPoint(i, i * i, 0, crosswalk_feature->mutable_crosswalk()->add_polygon());
  }
  MapFeature* bump_feature = scenario.add_map_features();
  bump_feature->set_id(6000);
  SetPoint(1, 1, 1, bump_feature->mutable_speed_bump()->add_polygon());
  MapFeature* driveway_feature = scenario.add_map_features();
  driveway_feature->set_id(7000);
  SetPoint(2, 2, 2, driveway_feature->mutable_driveway()->add_polygon());

  for (int t = 0; t < 3; ++t) {
    TrafficSignalLaneState* signal = scenario.add_dynamic_map_states()->add_lane_states();
    signal->set_lane(1000);
    signal->set_state(t == 2 ? TrafficSignalLaneState::LANE_STATE_GO
                             : TrafficSignalLaneState::LANE_STATE_STOP);
    if (t > 0) SetPoint(10, 0, 0, signal->mutable_stop_point());
  }
  return scenario;
}

TEST(RawSceneFromScenarioTest, MapsTracksAndScenarioFields) {
  const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(SmallScenario());
  ASSERT_TRUE(raw.ok()) << raw.status();
  EXPECT_EQ(raw->dataset, scene::DatasetId::kWaymo);
  EXPECT_EQ(raw->scenario_id, "small");
  EXPECT_EQ(raw->map_name, "");
  EXPECT_THAT(raw->timestamps_seconds, ElementsAre(0.0, 0.1, 0.2));
  EXPECT_EQ(raw->current_step, 1);
  EXPECT_EQ(raw->ego_track_index, 0);
  EXPECT_EQ(raw->focal_track_index, -1);
  ASSERT_EQ(raw->tracks.size(), 2u);

  const scene::RawTrack& car = raw->tracks[0];
  EXPECT_EQ(car.native_id, "17");
  EXPECT_EQ(car.numeric_id, 17);
  EXPECT_EQ(car.native_type, "TYPE_VEHICLE");
  EXPECT_EQ(car.type, scene::AgentType::kVehicle);
  ASSERT_EQ(car.states.size(), 3u);
  const scene::RawState& last = car.states[2];
  EXPECT_TRUE(last.valid);
  EXPECT_EQ(last.x, 102.0);
  EXPECT_EQ(last.y, -50.0);
  EXPECT_EQ(last.z, 1.5);
  EXPECT_EQ(last.length, 4.5);
  EXPECT_EQ(last.width, 2.0);
  EXPECT_EQ(last.height, 1.25);
  EXPECT_EQ(last.heading, 0.5);
  EXPECT_EQ(last.vx, 10.0);
  EXPECT_EQ(last.vy, -0.25);

  const scene::RawTrack& walker = raw->tracks[1];
  EXPECT_EQ(walker.native_id, "-3");
  EXPECT_EQ(walker.native_type, "TYPE_PEDESTRIAN");
  EXPECT_EQ(walker.type, scene::AgentType::kPedestrian);
  EXPECT_FALSE(walker.states[0].valid);
  EXPECT_EQ(walker.states[0].z, -1.0);
  EXPECT_EQ(walker.states[0].x, 0.0);
  EXPECT_TRUE(walker.states[1].valid);

  ASSERT_EQ(raw->tracks_to_predict.size(), 1u);
  EXPECT_EQ(raw->tracks_to_predict[0].track_index, 1);
  EXPECT_EQ(raw->tracks_to_predict[0].difficulty, scene::WoDifficulty::kLevel2);
  EXPECT_THAT(raw->objects_of_interest, ElementsAre(17, -3));
}

TEST(RawSceneFromScenarioTest, MapsEveryMapFeatureKind) {
  const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(SmallScenario());
  ASSERT_TRUE(raw.ok()) << raw.status();
  const scene::RawMap& map = raw->map;
  ASSERT_EQ(map.lanes.size(), 1u);
  const scene::RawLane& lane = map.lanes[0];
  EXPECT_EQ(lane.id, 1000);
  EXPECT_EQ(lane.type, scene::MapElementType::kVehicleLane);
  EXPECT_EQ(lane.wo_type, scene::WoLaneType::kSurfaceStreet);
  ASSERT_TRUE(lane.speed_limit.has_value());
  EXPECT_DOUBLE_EQ(*lane.speed_limit, 11.176);  // 25 mph = 25 * 0.44704 m/s
  EXPECT_TRUE(lane.interpolating);
  ASSERT_EQ(lane.centerline.size(), 2u);
  EXPECT_EQ(lane.centerline[1], Eigen::Vector3d(10, 0, 0.5));
  EXPECT_EQ(lane.centerline_source, scene::CenterlineSource::kStored);
  EXPECT_THAT(lane.predecessors, ElementsAre(999));
  EXPECT_THAT(lane.successors, ElementsAre(1001, 1002));
  ASSERT_EQ(lane.left_neighbors.size(), 1u);
  EXPECT_EQ(lane.left_neighbors[0].feature_id, 1003);
  EXPECT_EQ(lane.left_neighbors[0].self_end_index, 1);
  EXPECT_EQ(lane.left_neighbors[0].neighbor_start_index, 2);
  EXPECT_EQ(lane.left_neighbors[0].neighbor_end_index, 3);
  ASSERT_EQ(lane.left_neighbors[0].boundaries.size(), 1u);
  EXPECT_EQ(lane.left_neighbors[0].boundaries[0].boundary_type,
            scene::WoRoadLineType::kBrokenSingleWhite);
  EXPECT_TRUE(lane.right_neighbors.empty());
  EXPECT_TRUE(lane.left_boundaries.empty());
  ASSERT_EQ(lane.right_boundaries.size(), 1u);
  EXPECT_EQ(lane.right_boundaries[0].boundary_feature_id, 3000);

  ASSERT_EQ(map.road_lines.size(), 1u);
  EXPECT_EQ(map.road_lines[0].id, 2000);
  EXPECT_EQ(map.road_lines[0].type, scene::WoRoadLineType::kSolidDoubleYellow);
  EXPECT_EQ(map.road_lines[0].polyline.size(), 2u);
  ASSERT_EQ(map.road_edges.size(), 1u);
  EXPECT_EQ(map.road_edges[0].type, scene::WoRoadEdgeType::kMedian);
  ASSERT_EQ(map.stop_signs.size(), 1u);
  EXPECT_EQ(map.stop_signs[0].id, 4000);
  EXPECT_EQ(map.stop_signs[0].position, Eigen::Vector3d(9, -1, 0.25));
  EXPECT_THAT(map.stop_signs[0].lanes, ElementsAre(1000, 1001));
  ASSERT_EQ(map.crosswalks.size(), 1u);
  EXPECT_EQ(map.crosswalks[0].id, 5000);
  ASSERT_EQ(map.crosswalks[0].polygon.size(), 4u);
  EXPECT_EQ(map.crosswalks[0].polygon[3], Eigen::Vector3d(3, 9, 0));
  ASSERT_EQ(map.speed_bumps.size(), 1u);
  EXPECT_EQ(map.speed_bumps[0].id, 6000);
  ASSERT_EQ(map.driveways.size(), 1u);
  EXPECT_EQ(map.driveways[0].polygon[0], Eigen::Vector3d(2, 2, 2));
  EXPECT_TRUE(map.drivable_areas.empty());

  ASSERT_EQ(raw->dynamic_map_states.size(), 3u);
  const auto& first = raw->dynamic_map_states[0].lane_states;
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].lane, 1000);
  EXPECT_EQ(first[0].state, scene::TrafficSignalState::kStop);
  EXPECT_FALSE(first[0].stop_point.has_value());
  const auto& third = raw->dynamic_map_states[2].lane_states;
  EXPECT_EQ(third[0].state, scene::TrafficSignalState::kGo);
  ASSERT_TRUE(third[0].stop_point.has_value());
  EXPECT_EQ(*third[0].stop_point, Eigen::Vector3d(10, 0, 0));
}

TEST(RawSceneFromScenarioTest, MapsLaneAndAgentTypes) {
  struct LaneCase {
    LaneCenter::LaneType wire;
    scene::MapElementType element;
  };
  for (const LaneCase& c :
       {LaneCase{LaneCenter::TYPE_UNDEFINED, scene::MapElementType::kUnknown},
        LaneCase{LaneCenter::TYPE_FREEWAY, scene::MapElementType::kVehicleLane},
        LaneCase{LaneCenter::TYPE_BIKE_LANE, scene::MapElementType::kBikeLane}}) {
    Scenario scenario = SmallScenario();
    scenario.mutable_map_features(0)->mutable_lane()->set_type(c.wire);
    const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(scenario);
    ASSERT_TRUE(raw.ok()) << raw.status();
    EXPECT_EQ(raw->map.lanes[0].type, c.element) << c.wire;
    EXPECT_EQ(static_cast<int>(raw->map.lanes[0].wo_type), static_cast<int>(c.wire));
  }
  struct TypeCase {
    Track::ObjectType wire;
    const char* name;
    scene::AgentType type;
  };
  for (const TypeCase& c :
       {TypeCase{Track::TYPE_UNSET, "TYPE_UNSET", scene::AgentType::kUnknown},
        TypeCase{Track::TYPE_CYCLIST, "TYPE_CYCLIST", scene::AgentType::kCyclist},
        TypeCase{Track::TYPE_OTHER, "TYPE_OTHER", scene::AgentType::kOther}}) {
    Scenario scenario = SmallScenario();
    scenario.mutable_tracks(0)->set_object_type(c.wire);
    const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(scenario);
    ASSERT_TRUE(raw.ok()) << raw.status();
    EXPECT_EQ(raw->tracks[0].native_type, c.name);
    EXPECT_EQ(raw->tracks[0].type, c.type) << c.name;
  }
}

TEST(RawSceneFromScenarioTest, KeepsEnumValuesOutsideTheLists) {
  Scenario scenario = SmallScenario();
  scenario.mutable_tracks(0)->clear_object_type();
  scenario.mutable_tracks(0)->mutable_unknown_fields()->AddVarint(2, 7);
  scenario.mutable_dynamic_map_states(0)->mutable_lane_states(0)->clear_state();
  scenario.mutable_dynamic_map_states(0)
      ->mutable_lane_states(0)
      ->mutable_unknown_fields()
      ->AddVarint(2, 12);
  // Through bytes, so that the parser (not this test) decides where the values land.
  Scenario parsed;
  ASSERT_TRUE(parsed.ParseFromString(scenario.SerializeAsString()));
  EXPECT_FALSE(parsed.tracks(0).has_object_type());

  const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(parsed);
  ASSERT_TRUE(raw.ok()) << raw.status();
  EXPECT_EQ(raw->tracks[0].native_type, "7");
  EXPECT_EQ(raw->tracks[0].type, scene::AgentType::kUnknown);
  EXPECT_EQ(static_cast<int>(raw->dynamic_map_states[0].lane_states[0].state), 12);

  const absl::StatusOr<scene::RawScene> again = RawSceneFromScenario(ScenarioFromRawScene(*raw));
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(again->tracks[0].native_type, "7");
  EXPECT_EQ(static_cast<int>(again->dynamic_map_states[0].lane_states[0].state), 12);
}

TEST(RawSceneFromScenarioTest, SkipsUnknownFields) {
  const Scenario scenario = SmallScenario();
  std::string bytes = scenario.SerializeAsString();
  // Field 3, length-delimited, empty (as in a real file): tag (3 << 3) | 2.
  bytes += std::string("\x1a\x00", 2);
  // Field 99, varint 5: tag (99 << 3) | 0 = 792 = varint 0x98 0x06.
  bytes += std::string("\x98\x06\x05", 3);
  Scenario parsed;
  ASSERT_TRUE(parsed.ParseFromString(bytes));
  EXPECT_EQ(parsed.GetReflection()->GetUnknownFields(parsed).field_count(), 2);

  const absl::StatusOr<scene::RawScene> expected = RawSceneFromScenario(scenario);
  const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(parsed);
  ASSERT_TRUE(expected.ok()) << expected.status();
  ASSERT_TRUE(raw.ok()) << raw.status();
  ExpectRawScenesEqual(*raw, *expected);
}

TEST(RawSceneFromScenarioTest, SurvivesTruncatedAndMutatedBytes) {
  const std::string bytes = SmallScenario().SerializeAsString();
  int converted = 0;
  for (size_t size = 0; size <= bytes.size(); ++size) {
    for (int flip = 0; flip < 2; ++flip) {
      std::string mutated = bytes.substr(0, size);
      if (flip == 1 && size > 0) mutated[size / 2] = static_cast<char>(mutated[size / 2] ^ 0x5A);
      Scenario parsed;
      if (!parsed.ParseFromString(mutated)) continue;
      converted += RawSceneFromScenario(parsed).ok();
    }
  }
  // The untouched full message converts; most damaged ones are rejected without a crash.
  EXPECT_GE(converted, 1);
}

TEST(ScenarioFromRawSceneTest, RoundTripsThroughBytes) {
  const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(SmallScenario());
  ASSERT_TRUE(raw.ok()) << raw.status();
  Scenario parsed;
  ASSERT_TRUE(parsed.ParseFromString(ScenarioFromRawScene(*raw).SerializeAsString()));
  const absl::StatusOr<scene::RawScene> again = RawSceneFromScenario(parsed);
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectRawScenesEqual(*again, *raw);
}

TEST(ScenarioFromRawSceneTest, WritesMissingEgoAsUnsetAndTypesFromAgentType) {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = "built";
  raw.timestamps_seconds = {0.0};
  raw.tracks.resize(1);
  raw.tracks[0].native_id = "5";
  raw.tracks[0].numeric_id = 5;
  raw.tracks[0].type = scene::AgentType::kPedestrian;
  raw.tracks[0].states.resize(1);
  const Scenario scenario = ScenarioFromRawScene(raw);
  EXPECT_FALSE(scenario.has_sdc_track_index());
  ASSERT_EQ(scenario.tracks_size(), 1);
  EXPECT_EQ(scenario.tracks(0).id(), 5);
  EXPECT_EQ(scenario.tracks(0).object_type(), Track::TYPE_PEDESTRIAN);
  EXPECT_EQ(scenario.current_time_index(), 0);
}

TEST(RawSceneFromScenarioTest, ReportsMissingAndInconsistentFields) {
  struct Case {
    const char* name;
    void (*corrupt)(Scenario*);
    const char* message;
  };
  const Case cases[] = {
      {"no id", [](Scenario* s) { s->clear_scenario_id(); }, "no scenario_id"},
      {"no timestamps", [](Scenario* s) { s->clear_timestamps_seconds(); },
       "'small': no timestamps_seconds"},
      {"no current", [](Scenario* s) { s->clear_current_time_index(); },
       "'small': no current_time_index"},
      {"track id", [](Scenario* s) { s->mutable_tracks(1)->clear_id(); }, "tracks[1] has no id"},
      {"states", [](Scenario* s) { s->mutable_tracks(1)->mutable_states()->RemoveLast(); },
       "tracks[1] (id -3) has 2 states for 3 timestamps_seconds"},
      {"sdc", [](Scenario* s) { s->set_sdc_track_index(2); },
       "'small': sdc_track_index 2 is not a track index (2 tracks)"},
      {"sdc negative", [](Scenario* s) { s->set_sdc_track_index(-1); }, "sdc_track_index -1"},
      {"predict", [](Scenario* s) { s->mutable_tracks_to_predict(0)->set_track_index(9); },
       "tracks_to_predict[0].track_index 9"},
      {"feature", [](Scenario* s) { s->mutable_map_features(3)->clear_feature_data(); },
       "map_features[3] (id 4000) has no known kind"},
      {"current range", [](Scenario* s) { s->set_current_time_index(3); }, "small"},
      {"time order", [](Scenario* s) { s->set_timestamps_seconds(2, 0.1); }, "small"},
      {"dynamic states", [](Scenario* s) { s->mutable_dynamic_map_states()->RemoveLast(); },
       "small"},
  };
  for (const Case& c : cases) {
    Scenario scenario = SmallScenario();
    c.corrupt(&scenario);
    const absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(scenario);
    ASSERT_FALSE(raw.ok()) << c.name;
    EXPECT_EQ(raw.status().code(), absl::StatusCode::kInvalidArgument) << c.name;
    EXPECT_THAT(std::string(raw.status().message()), HasSubstr(c.message)) << c.name;
  }
}

}  // namespace
}  // namespace trajbench::waymo
