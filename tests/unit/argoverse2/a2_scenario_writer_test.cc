#include "datasets/argoverse2/a2_scenario_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_time_axis.h"
#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/parquet_footer.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {
namespace {

using scene::A2TrackCategory;
using scene::AgentType;
using scene::MapElementType;
using scene::RawScene;
using scene::RawState;
using scene::RawTrack;
using ::testing::HasSubstr;

constexpr char kSampleDir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";

// A fresh, empty directory under the system temp directory.
std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  return dir;
}

void ExpectSameState(const RawState& a, const RawState& b, const std::string& where) {
  EXPECT_EQ(a.valid, b.valid) << where;
  EXPECT_EQ(a.x, b.x) << where;
  EXPECT_EQ(a.y, b.y) << where;
  EXPECT_EQ(a.z, b.z) << where;
  EXPECT_EQ(a.heading, b.heading) << where;
  EXPECT_EQ(a.vx, b.vx) << where;
  EXPECT_EQ(a.vy, b.vy) << where;
  EXPECT_EQ(a.length, b.length) << where;
  EXPECT_EQ(a.width, b.width) << where;
  EXPECT_EQ(a.height, b.height) << where;
}

void ExpectSameScene(const RawScene& a, const RawScene& b) {
  EXPECT_EQ(a.dataset, b.dataset);
  EXPECT_EQ(a.scenario_id, b.scenario_id);
  EXPECT_EQ(a.map_name, b.map_name);
  EXPECT_EQ(a.timestamps_seconds, b.timestamps_seconds);
  EXPECT_EQ(a.current_step, b.current_step);
  EXPECT_EQ(a.ego_track_index, b.ego_track_index);
  EXPECT_EQ(a.focal_track_index, b.focal_track_index);
  EXPECT_EQ(a.a2.start_timestamp_ns, b.a2.start_timestamp_ns);
  EXPECT_EQ(a.a2.end_timestamp_ns, b.a2.end_timestamp_ns);
  EXPECT_EQ(a.a2.map_id, b.a2.map_id);
  EXPECT_EQ(a.a2.slice_id, b.a2.slice_id);
  EXPECT_TRUE(b.tracks_to_predict.empty());
  EXPECT_TRUE(b.objects_of_interest.empty());
  EXPECT_TRUE(b.dynamic_map_states.empty());
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    const RawTrack& ta = a.tracks[i];
    const RawTrack& tb = b.tracks[i];
    EXPECT_EQ(ta.native_id, tb.native_id);
    EXPECT_EQ(ta.numeric_id, tb.numeric_id);
    EXPECT_EQ(ta.native_type, tb.native_type);
    EXPECT_EQ(ta.type, tb.type);
    EXPECT_EQ(ta.a2_category, tb.a2_category);
    ASSERT_EQ(ta.states.size(), tb.states.size());
    for (size_t t = 0; t < ta.states.size(); ++t) {
      ExpectSameState(ta.states[t], tb.states[t], ta.native_id + " step " + std::to_string(t));
    }
  }
  ASSERT_EQ(a.map.lanes.size(), b.map.lanes.size());
  for (size_t i = 0; i < a.map.lanes.size(); ++i) {
    const scene::RawLane& la = a.map.lanes[i];
    const scene::RawLane& lb = b.map.lanes[i];
    EXPECT_EQ(la.id, lb.id);
    EXPECT_EQ(la.type, lb.type);
    EXPECT_EQ(la.centerline, lb.centerline);
    EXPECT_EQ(la.centerline_source, lb.centerline_source);
    EXPECT_EQ(la.left_boundary, lb.left_boundary);
    EXPECT_EQ(la.right_boundary, lb.right_boundary);
    EXPECT_EQ(la.left_mark_type, lb.left_mark_type);
    EXPECT_EQ(la.right_mark_type, lb.right_mark_type);
    EXPECT_EQ(la.is_intersection, lb.is_intersection);
    EXPECT_EQ(la.predecessors, lb.predecessors);
    EXPECT_EQ(la.successors, lb.successors);
    ASSERT_EQ(la.left_neighbors.size(), lb.left_neighbors.size());
    ASSERT_EQ(la.right_neighbors.size(), lb.right_neighbors.size());
    if (!la.left_neighbors.empty()) {
      EXPECT_EQ(la.left_neighbors[0].feature_id, lb.left_neighbors[0].feature_id);
    }
    if (!la.right_neighbors.empty()) {
      EXPECT_EQ(la.right_neighbors[0].feature_id, lb.right_neighbors[0].feature_id);
    }
  }
  ASSERT_EQ(a.map.crosswalks.size(), b.map.crosswalks.size());
  for (size_t i = 0; i < a.map.crosswalks.size(); ++i) {
    EXPECT_EQ(a.map.crosswalks[i].id, b.map.crosswalks[i].id);
    EXPECT_EQ(a.map.crosswalks[i].polygon, b.map.crosswalks[i].polygon);
  }
  ASSERT_EQ(a.map.drivable_areas.size(), b.map.drivable_areas.size());
  for (size_t i = 0; i < a.map.drivable_areas.size(); ++i) {
    EXPECT_EQ(a.map.drivable_areas[i].id, b.map.drivable_areas[i].id);
    EXPECT_EQ(a.map.drivable_areas[i].polygon, b.map.drivable_areas[i].polygon);
  }
}

RawTrack MakeTrack(const std::string& id, int64_t numeric_id, const std::string& type,
                   AgentType agent_type, A2TrackCategory category, int first, int last) {
  RawTrack track;
  track.native_id = id;
  track.numeric_id = numeric_id;
  track.native_type = type;
  track.type = agent_type;
  track.a2_category = category;
  track.states.resize(110);
  for (int t = first; t <= last; ++t) {
    RawState& state = track.states[t];
    state.valid = true;
    state.x = -421.9219115808992 + 0.1 * t;
    state.y = 1445.48246131829 - t / 3.0;
    state.heading = -3.141592653589793 + 1e-3 * t;
    state.vx = 1.0 / (t + 1);
    state.vy = -2.5e-12 * t;
  }
  return track;
}

// A hand-built A2 scene: a focal track with a gap, the AV, a static object, one lane with a stored
// and one with a derived centerline, a crossing and a drivable area.
RawScene HandBuiltScene() {
  RawScene scene;
  scene.dataset = scene::DatasetId::kArgoverse2;
  scene.scenario_id = "hand-built-0001";
  scene.map_name = "miami";
  scene.current_step = 49;
  scene.a2.start_timestamp_ns = 315986559459579008.0;
  scene.a2.end_timestamp_ns = 315986570359579008.0;
  scene.a2.map_id = uint64_t{18446744073709551000u};
  scene.timestamps_seconds =
      A2TimestampsSeconds(scene.a2.start_timestamp_ns, scene.a2.end_timestamp_ns, 110);
  scene.tracks.push_back(
      MakeTrack("AV", -1, "vehicle", AgentType::kVehicle, A2TrackCategory::kUnscoredTrack, 0, 109));
  scene.tracks.push_back(
      MakeTrack("42", 42, "cyclist", AgentType::kCyclist, A2TrackCategory::kFocalTrack, 3, 109));
  scene.tracks[1].states[70] = RawState();
  scene.tracks.push_back(MakeTrack("900", 900, "construction", AgentType::kStatic,
                                   A2TrackCategory::kTrackFragment, 10, 12));
  scene.ego_track_index = 0;
  scene.focal_track_index = 1;
  scene::RawLane stored;
  stored.id = 11;
  stored.type = MapElementType::kBusLane;
  stored.centerline = {{0.5, 0.0, 0.0}, {0.5, 10.0, 0.0}};
  stored.left_boundary = {{0.0, 0.0, 1.5}, {0.0, 10.0, 1.25}};
  stored.right_boundary = {{1.0, 0.0, 1.5}, {1.0, 10.0, 1.25}};
  stored.left_mark_type = "SOLID_DASH_WHITE";
  stored.right_mark_type = "NONE";
  stored.is_intersection = true;
  stored.predecessors = {5};
  stored.left_neighbors.resize(1);
  stored.left_neighbors[0].feature_id = 12;
  scene.map.lanes.push_back(stored);
  scene::RawLane derived;
  derived.id = 12;
  derived.type = MapElementType::kVehicleLane;
  derived.left_boundary = {{-1.0, 0.0, 0.0}};
  derived.right_boundary = {{0.0, 0.0, 0.0}, {0.0, 10.0, 0.0}};
  derived.centerline = {{-0.5, 0.0, 0.0}, {-0.5, 5.0, 0.0}};
  derived.centerline_source = scene::CenterlineSource::kDerivedFromBoundaries;
  derived.left_mark_type = "NONE";
  derived.right_mark_type = "DASHED_WHITE";
  derived.successors = {11, 999999};
  scene.map.lanes.push_back(derived);
  scene.map.crosswalks.push_back(
      {.id = 3, .polygon = {{0, 0, 0}, {0, 4, 0}, {3, 4, 0}, {3, 0, 0}}});
  scene.map.drivable_areas.push_back(
      {.id = 8, .polygon = {{-5, -5, 0.25}, {5, -5, 0.25}, {5, 15, 0.5}, {-5, 15, 0.5}}});
  return scene;
}

TEST(WriteA2ScenarioDirTest, HandBuiltSceneRoundTrips) {
  const RawScene scene = HandBuiltScene();
  ASSERT_TRUE(CheckA2Writable(scene).ok()) << CheckA2Writable(scene);
  const std::filesystem::path out = TempDir("a2_scenario_writer_test_hand");
  ASSERT_TRUE(WriteA2ScenarioDir(scene, out.string()).ok());
  const std::filesystem::path dir = out / "hand-built-0001";
  EXPECT_TRUE(std::filesystem::exists(dir / "scenario_hand-built-0001.parquet"));
  EXPECT_TRUE(std::filesystem::exists(dir / "log_map_archive_hand-built-0001.json"));
  absl::StatusOr<RawScene> again = ReadA2ScenarioDir(dir.string());
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectSameScene(scene, *again);
  // Every column chunk is SNAPPY-compressed.
  absl::StatusOr<std::vector<uint8_t>> bytes =
      ReadFileBytes((dir / "scenario_hand-built-0001.parquet").string());
  ASSERT_TRUE(bytes.ok()) << bytes.status();
  absl::StatusOr<FileMetaData> footer = ParseParquetFooter(*bytes, "written");
  ASSERT_TRUE(footer.ok()) << footer.status();
  ASSERT_EQ(footer->row_groups.size(), 1u);
  ASSERT_EQ(footer->row_groups[0].columns.size(), 18u);
  for (const ColumnChunk& chunk : footer->row_groups[0].columns) {
    ASSERT_TRUE(chunk.meta_data.has_value());
    EXPECT_EQ(chunk.meta_data->codec, CompressionCodec::kSnappy);
  }
  std::filesystem::remove_all(out);
}

// 110 (AV) + 106 (focal steps 3..109 without 70) + 3 rows, ordered by track then timestep, all
// OPTIONAL.
TEST(A2TableFromRawSceneTest, LayoutOfTheTable) {
  const ParquetTable table = A2TableFromRawScene(HandBuiltScene());
  EXPECT_EQ(table.num_rows, 110 + 106 + 3);
  const std::vector<std::string> names = {
      "observed",    "track_id",        "object_type",   "object_category", "timestep",
      "position_x",  "position_y",      "heading",       "velocity_x",      "velocity_y",
      "scenario_id", "start_timestamp", "end_timestamp", "num_timestamps",  "focal_track_id",
      "city",        "map_id",          "slice_id"};
  ASSERT_EQ(table.columns.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(table.columns[i].name, names[i]);
    EXPECT_EQ(table.columns[i].repetition, Repetition::kOptional) << names[i];
  }
  absl::StatusOr<std::vector<std::optional<int64_t>>> steps = Int64Column(table, "timestep");
  absl::StatusOr<std::vector<std::optional<std::string>>> ids = StringColumn(table, "track_id");
  ASSERT_TRUE(steps.ok() && ids.ok());
  EXPECT_EQ((*ids)[0], "AV");
  EXPECT_EQ((*steps)[109], 109);
  EXPECT_EQ((*ids)[110], "42");
  EXPECT_EQ((*steps)[110], 3);
  EXPECT_EQ((*steps)[110 + 67], 71);  // step 70 is invalid and has no row
  EXPECT_EQ((*ids)[218], "900");
  EXPECT_EQ((*steps)[218], 12);
  absl::StatusOr<std::vector<std::optional<std::string>>> slice = StringColumn(table, "slice_id");
  ASSERT_TRUE(slice.ok());
  EXPECT_FALSE((*slice)[0].has_value());
}

TEST(WriteA2ScenarioDirTest, SampleScenarioRoundTrips) {
  if (!std::filesystem::exists(kSampleDir))
    GTEST_SKIP() << "sample A2 scenario absent: " << kSampleDir;
  absl::StatusOr<RawScene> scene = ReadA2ScenarioDir(kSampleDir);
  ASSERT_TRUE(scene.ok()) << scene.status();
  const std::filesystem::path out = TempDir("a2_scenario_writer_test_sample");
  absl::Status written = WriteA2ScenarioDir(*scene, out.string());
  ASSERT_TRUE(written.ok()) << written;
  absl::StatusOr<RawScene> again = ReadA2ScenarioDir((out / scene->scenario_id).string());
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectSameScene(*scene, *again);
  std::filesystem::remove_all(out);
}

TEST(CheckA2WritableTest, RejectsWhatTheReaderCannotGiveBack) {
  RawScene wo = HandBuiltScene();
  wo.dataset = scene::DatasetId::kWaymo;
  EXPECT_THAT(CheckA2Writable(wo).message(), HasSubstr("not an A2 scene"));
  RawScene bad_id = HandBuiltScene();
  bad_id.scenario_id = "../x";
  EXPECT_THAT(CheckA2Writable(bad_id).message(), HasSubstr("file name"));
  RawScene step = HandBuiltScene();
  step.current_step = 10;
  EXPECT_THAT(CheckA2Writable(step).message(), HasSubstr("current_step 10"));
  RawScene times = HandBuiltScene();
  times.timestamps_seconds[5] += 1e-3;
  EXPECT_THAT(CheckA2Writable(times).message(), HasSubstr("timestamps_seconds[5]"));
  RawScene no_focal = HandBuiltScene();
  no_focal.focal_track_index = -1;
  EXPECT_THAT(CheckA2Writable(no_focal).message(), HasSubstr("no focal track"));
  RawScene ego = HandBuiltScene();
  ego.ego_track_index = 2;
  EXPECT_THAT(CheckA2Writable(ego).message(), HasSubstr("ego_track_index 2"));
  RawScene box = HandBuiltScene();
  box.tracks[1].states[20].length = 4.0;
  EXPECT_THAT(CheckA2Writable(box).message(), HasSubstr("track 1 ('42') step 20"));
  RawScene invalid = HandBuiltScene();
  invalid.tracks[2].states[0].x = 1.0;
  EXPECT_THAT(CheckA2Writable(invalid).message(), HasSubstr("track 2 ('900') step 0"));
  RawScene empty_track = HandBuiltScene();
  for (RawState& state : empty_track.tracks[2].states) state = RawState();
  EXPECT_THAT(CheckA2Writable(empty_track).message(), HasSubstr("no valid state"));
  RawScene type = HandBuiltScene();
  type.tracks[1].type = AgentType::kVehicle;
  EXPECT_THAT(CheckA2Writable(type).message(), HasSubstr("not the mapping of 'cyclist'"));
  RawScene numeric = HandBuiltScene();
  numeric.tracks[1].numeric_id = 43;
  EXPECT_THAT(CheckA2Writable(numeric).message(), HasSubstr("numeric_id 43"));
  RawScene category = HandBuiltScene();
  category.tracks[0].a2_category.reset();
  EXPECT_THAT(CheckA2Writable(category).message(), HasSubstr("no category"));
  RawScene wo_fields = HandBuiltScene();
  wo_fields.objects_of_interest = {42};
  EXPECT_THAT(CheckA2Writable(wo_fields).message(), HasSubstr("WO-only"));
  RawScene map = HandBuiltScene();
  map.map.road_edges.resize(1);
  EXPECT_THAT(CheckA2Writable(map).message(), HasSubstr("map:"));
  RawScene unvalidated = HandBuiltScene();
  unvalidated.tracks[1].states.pop_back();
  EXPECT_FALSE(CheckA2Writable(unvalidated).ok());
  EXPECT_FALSE(
      WriteA2ScenarioDir(unvalidated, TempDir("a2_scenario_writer_test_bad").string()).ok());
}

}  // namespace
}  // namespace trajbench::argoverse2
