#include "clients/cli/scene_summary.h"

#include <gtest/gtest.h>

#include <string>

namespace trajbench::cli {
namespace {

scene::RawTrack Track(const std::string& id, const std::string& native_type, int steps,
                      int valid_steps) {
  scene::RawTrack track;
  track.native_id = id;
  track.native_type = native_type;
  track.states.resize(steps);
  for (int i = 0; i < valid_steps; ++i) track.states[i].valid = true;
  return track;
}

// Three tracks over 4 steps with 4 + 2 + 0 valid states; one focal and one scored track.
scene::RawScene SmallA2Scene() {
  scene::RawScene raw;
  raw.scenario_id = "s1";
  raw.timestamps_seconds = {0.0, 0.1, 0.2, 0.3};
  raw.tracks.push_back(Track("AV", "vehicle", 4, 4));
  raw.tracks.push_back(Track("7", "riderless_bicycle", 4, 2));
  raw.tracks.push_back(Track("8", "vehicle", 4, 0));
  raw.tracks[0].a2_category = scene::A2TrackCategory::kUnscoredTrack;
  raw.tracks[1].a2_category = scene::A2TrackCategory::kFocalTrack;
  raw.tracks[2].a2_category = scene::A2TrackCategory::kScoredTrack;
  raw.focal_track_index = 1;
  raw.map.lanes.resize(3);
  raw.map.lanes[0].type = scene::MapElementType::kVehicleLane;
  raw.map.lanes[1].type = scene::MapElementType::kVehicleLane;
  raw.map.lanes[2].type = scene::MapElementType::kBikeLane;
  raw.map.crosswalks.resize(1);
  raw.map.drivable_areas.resize(2);
  return raw;
}

TEST(NativeTypeLabelTest, StripsTheWaymoPrefixAndLowers) {
  EXPECT_EQ(NativeTypeLabel(Track("1", "TYPE_CYCLIST", 1, 0)), "cyclist");
  EXPECT_EQ(NativeTypeLabel(Track("1", "riderless_bicycle", 1, 0)), "riderless_bicycle");
  EXPECT_EQ(NativeTypeLabel(Track("1", "7", 1, 0)), "7");
}

TEST(SceneSummaryTest, RawScenesAreSummed) {
  SceneSummary summary;
  summary.kind = "a2_scenario";
  AddRawScene(SmallA2Scene(), summary);
  scene::RawScene second = SmallA2Scene();
  second.scenario_id = "s2";
  AddRawScene(second, summary);
  const nlohmann::json json = SummaryToJson(summary);
  EXPECT_EQ(json["kind"], "a2_scenario");
  EXPECT_EQ(json["scenes"], 2);
  EXPECT_EQ(json["tracks"], 6);
  EXPECT_EQ(json["tracks_by_type"], (nlohmann::json{{"vehicle", 4}, {"riderless_bicycle", 2}}));
  EXPECT_EQ(json["valid_states"], 12);
  EXPECT_EQ(json["targets"], 4);  // focal + scored in each scene
  EXPECT_EQ(json["map_elements_by_type"],
            (nlohmann::json{
                {"vehicle_lane", 4}, {"bike_lane", 2}, {"crosswalk", 2}, {"drivable_area", 4}}));
  EXPECT_EQ(json["scenario_ids"], (nlohmann::json{"s1", "s2"}));
  EXPECT_FALSE(json.contains("rollouts"));
}

TEST(SceneSummaryTest, KeysThatDoNotApplyAreOmitted) {
  SceneSummary summary;
  summary.kind = "wo_sim_agents_submission";
  summary.scenes = 1;
  summary.rollouts = 32;
  summary.tracks = 50;
  summary.scenario_ids = {"abc"};
  const nlohmann::json json = SummaryToJson(summary);
  EXPECT_EQ(json["rollouts"], 32);
  EXPECT_EQ(json["tracks"], 50);
  EXPECT_FALSE(json.contains("tracks_by_type"));
  EXPECT_FALSE(json.contains("valid_states"));
  EXPECT_FALSE(json.contains("map_elements_by_type"));
  EXPECT_FALSE(json.contains("targets"));
}

TEST(SceneSummaryTest, HomogenizedSceneCountsHistoryAndFuture) {
  scene::Scene scene;
  scene.input.scene_id = "h1";
  scene.input.num_history_steps = 3;
  scene::AgentHistory agent;
  agent.type = scene::AgentType::kPedestrian;
  agent.valid = scene::StepMask::Constant(3, true);
  agent.valid(0) = false;
  scene.input.agents = {agent, agent};
  scene.input.target_agents = {1};
  scene::AgentFuture future;
  future.valid = scene::StepMask::Constant(5, true);
  scene.truth.agents = {future, future};
  scene::MapElement lane;
  lane.type = scene::MapElementType::kVehicleLane;
  scene.input.map = {lane};
  scene::MapElement edge;
  edge.type = scene::MapElementType::kRoadEdge;
  scene.truth.map.road_edges = {edge, edge};
  SceneSummary summary;
  AddScene(scene, summary);
  const nlohmann::json json = SummaryToJson(summary);
  EXPECT_EQ(json["tracks"], 2);
  EXPECT_EQ(json["tracks_by_type"], (nlohmann::json{{"pedestrian", 2}}));
  EXPECT_EQ(json["valid_states"], 2 * (2 + 5));
  EXPECT_EQ(json["targets"], 1);
  EXPECT_EQ(json["map_elements_by_type"], (nlohmann::json{{"vehicle_lane", 1}, {"road_edge", 2}}));
}

}  // namespace
}  // namespace trajbench::cli
