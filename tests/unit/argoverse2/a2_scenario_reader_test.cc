#include "datasets/argoverse2/a2_scenario_reader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/argoverse2/parquet_writer.h"

namespace trajbench::argoverse2 {
namespace {

using scene::A2TrackCategory;
using scene::AgentType;
using scene::RawScene;
using scene::RawTrack;
using ::testing::HasSubstr;

constexpr char kSampleDir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";

int TrackIndex(const RawScene& scene, const std::string& id) {
  for (size_t i = 0; i < scene.tracks.size(); ++i) {
    if (scene.tracks[i].native_id == id) return static_cast<int>(i);
  }
  return -1;
}

int ValidCount(const RawTrack& track) {
  int count = 0;
  for (const scene::RawState& state : track.states) count += state.valid;
  return count;
}

// Every check value of argoverse2.md section 1 and 2 for the sample scenario.
TEST(ReadA2ScenarioDirTest, SampleScenarioMatchesReference) {
  if (!std::filesystem::exists(kSampleDir))
    GTEST_SKIP() << "sample A2 scenario absent: " << kSampleDir;
  absl::StatusOr<RawScene> scene = ReadA2ScenarioDir(kSampleDir);
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->dataset, scene::DatasetId::kArgoverse2);
  EXPECT_EQ(scene->scenario_id, "0a1e6f0a-1817-4a98-b02e-db8c9327d151");
  EXPECT_EQ(scene->map_name, "austin");
  EXPECT_EQ(scene->a2.map_id, std::optional<uint64_t>(74806));
  EXPECT_EQ(scene->a2.slice_id, std::optional<std::string>("7bef7e1f-8c90-4ba5-b39e-b3f134aa5bbe"));
  EXPECT_EQ(scene->current_step, 49);
  ASSERT_EQ(scene->timestamps_seconds.size(), 110u);
  EXPECT_EQ(scene->a2.start_timestamp_ns, 315986559459579008.0);
  EXPECT_EQ(scene->a2.end_timestamp_ns, 315986570359579008.0);
  EXPECT_EQ(scene->timestamps_seconds.front(), 315986559459579008.0 / 1e9);
  EXPECT_EQ(scene->timestamps_seconds.back(), 315986570359579008.0 / 1e9);
  EXPECT_NEAR(scene->timestamps_seconds[50] - scene->timestamps_seconds[49], 0.1, 1e-6);

  ASSERT_EQ(scene->tracks.size(), 58u);
  int rows = 0;
  int present_at_49 = 0;
  std::map<int, int> categories;
  std::map<std::string, int> types;
  for (const RawTrack& track : scene->tracks) {
    rows += ValidCount(track);
    present_at_49 += track.states[49].valid;
    ASSERT_TRUE(track.a2_category.has_value()) << track.native_id;
    ++categories[static_cast<int>(*track.a2_category)];
    ++types[track.native_type];
    for (const scene::RawState& state : track.states) {
      EXPECT_EQ(state.z, 0.0);
      EXPECT_EQ(state.length, 0.0);
    }
  }
  EXPECT_EQ(rows, 2434);
  EXPECT_EQ(present_at_49, 25);
  EXPECT_EQ(categories, (std::map<int, int>{{0, 51}, {1, 5}, {2, 1}, {3, 1}}));
  EXPECT_EQ(types, (std::map<std::string, int>{{"vehicle", 32},
                                               {"pedestrian", 12},
                                               {"static", 8},
                                               {"riderless_bicycle", 4},
                                               {"background", 2}}));

  // The first row of the file (parquet README dump).
  const RawTrack& first = scene->tracks[0];
  EXPECT_EQ(first.native_id, "138902");
  EXPECT_EQ(first.numeric_id, 138902);
  EXPECT_EQ(first.type, AgentType::kVehicle);
  ASSERT_TRUE(first.states[0].valid);
  EXPECT_EQ(first.states[0].x, -436.08988329375012);
  EXPECT_EQ(first.states[0].y, 1311.1898651654426);
  EXPECT_EQ(first.states[0].heading, 1.9238037325219834);
  EXPECT_EQ(first.states[0].vx, -0.72359870824572958);
  EXPECT_EQ(first.states[0].vy, 2.3575063810512873);

  const int focal = TrackIndex(*scene, "138951");
  ASSERT_GE(focal, 0);
  EXPECT_EQ(scene->focal_track_index, focal);
  const RawTrack& focal_track = scene->tracks[focal];
  EXPECT_EQ(focal_track.native_type, "vehicle");
  EXPECT_EQ(focal_track.type, AgentType::kVehicle);
  EXPECT_EQ(focal_track.a2_category, A2TrackCategory::kFocalTrack);
  ASSERT_TRUE(focal_track.states[49].valid);
  EXPECT_EQ(focal_track.states[49].x, -421.9219115808992);
  EXPECT_EQ(focal_track.states[49].y, 1445.48246131829);
  ASSERT_TRUE(focal_track.states[109].valid);
  EXPECT_EQ(focal_track.states[109].x, -421.86923102097796);
  EXPECT_EQ(focal_track.states[109].y, 1447.3671346615292);

  const int scored = TrackIndex(*scene, "139344");
  ASSERT_GE(scored, 0);
  EXPECT_EQ(scene->tracks[scored].a2_category, A2TrackCategory::kScoredTrack);
  EXPECT_EQ(ValidCount(scene->tracks[scored]), 110);
  EXPECT_EQ(scene::ScoredTrackIndices(*scene),
            (std::vector<int>{std::min(focal, scored), std::max(focal, scored)}));

  const int av = TrackIndex(*scene, "AV");
  ASSERT_GE(av, 0);
  EXPECT_EQ(scene->ego_track_index, av);
  EXPECT_EQ(scene->tracks[av].numeric_id, -1);
  EXPECT_EQ(scene->tracks[av].a2_category, A2TrackCategory::kUnscoredTrack);
  EXPECT_EQ(ValidCount(scene->tracks[av]), 110);

  EXPECT_EQ(scene->map.drivable_areas.size(), 2u);
  EXPECT_EQ(scene->map.lanes.size(), 71u);
  EXPECT_EQ(scene->map.crosswalks.size(), 6u);
}

TEST(ReadA2ScenarioDirTest, MissingFilesAreNamed) {
  const std::filesystem::path empty =
      std::filesystem::temp_directory_path() / "a2_scenario_reader_test_empty";
  std::filesystem::create_directories(empty);
  absl::StatusOr<RawScene> scene = ReadA2ScenarioDir(empty.string());
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("found 0 and 0"));
  std::filesystem::remove_all(empty);
  EXPECT_FALSE(ReadA2ScenarioDir("/nonexistent/a2/dir").ok());
}

// One row of a hand-built scenario table; every column can be changed or nulled.
struct Row {
  std::optional<bool> observed;
  std::optional<std::string> track_id;
  std::optional<std::string> object_type = "vehicle";
  std::optional<int64_t> object_category = 1;
  std::optional<int64_t> timestep;
  std::optional<double> position_x = 1.0;
  std::optional<double> position_y = 2.0;
  std::optional<double> heading = 0.5;
  std::optional<double> velocity_x = 3.0;
  std::optional<double> velocity_y = 4.0;
  std::optional<std::string> scenario_id = "s1";
  std::optional<double> start_timestamp = 1e9;
  std::optional<double> end_timestamp = 7e9;
  std::optional<int64_t> num_timestamps = 61;
  std::optional<std::string> focal_track_id = "7";
  std::optional<std::string> city = "pittsburgh";
  std::optional<uint64_t> map_id = 99;
  std::optional<std::string> slice_id = "slice";
};

Row MakeRow(const std::string& track, int64_t step) {
  Row row;
  row.track_id = track;
  row.timestep = step;
  row.observed = step <= 49;
  return row;
}

template <typename T>
std::vector<std::optional<T>> Collect(const std::vector<Row>& rows, std::optional<T> Row::*member) {
  std::vector<std::optional<T>> values;
  for (const Row& row : rows) values.push_back(row.*member);
  return values;
}

ParquetTable MakeTable(const std::vector<Row>& rows) {
  ParquetTable table;
  table.source = "table.parquet";
  table.num_rows = static_cast<int64_t>(rows.size());
  table.columns = {
      MakeBoolColumn("observed", Collect(rows, &Row::observed)),
      MakeStringColumn("track_id", Collect(rows, &Row::track_id)),
      MakeStringColumn("object_type", Collect(rows, &Row::object_type)),
      MakeInt64Column("object_category", Collect(rows, &Row::object_category)),
      MakeInt64Column("timestep", Collect(rows, &Row::timestep)),
      MakeDoubleColumn("position_x", Collect(rows, &Row::position_x)),
      MakeDoubleColumn("position_y", Collect(rows, &Row::position_y)),
      MakeDoubleColumn("heading", Collect(rows, &Row::heading)),
      MakeDoubleColumn("velocity_x", Collect(rows, &Row::velocity_x)),
      MakeDoubleColumn("velocity_y", Collect(rows, &Row::velocity_y)),
      MakeStringColumn("scenario_id", Collect(rows, &Row::scenario_id)),
      MakeDoubleColumn("start_timestamp", Collect(rows, &Row::start_timestamp)),
      MakeDoubleColumn("end_timestamp", Collect(rows, &Row::end_timestamp)),
      MakeInt64Column("num_timestamps", Collect(rows, &Row::num_timestamps)),
      MakeStringColumn("focal_track_id", Collect(rows, &Row::focal_track_id)),
      MakeStringColumn("city", Collect(rows, &Row::city)),
      MakeUint64Column("map_id", Collect(rows, &Row::map_id)),
      MakeStringColumn("slice_id", Collect(rows, &Row::slice_id)),
  };
  return table;
}

// Track "7" at steps 48, 49, 60 (rows 0-2), then "AV" at steps 0, 1 (rows 3-4).
std::vector<Row> SmallRows() {
  std::vector<Row> rows = {MakeRow("7", 48), MakeRow("7", 49), MakeRow("7", 60), MakeRow("AV", 0),
                           MakeRow("AV", 1)};
  rows[0].object_category = 3;
  rows[1].object_category = 3;
  rows[2].object_category = 3;
  rows[2].position_x = -5.5;
  rows[3].object_type = "bus";
  rows[4].object_type = "bus";
  return rows;
}

absl::Status TableError(const std::vector<Row>& rows) {
  return RawSceneFromA2Table(MakeTable(rows), {}).status();
}

TEST(RawSceneFromA2TableTest, LongFormatToTracks) {
  absl::StatusOr<RawScene> scene = RawSceneFromA2Table(MakeTable(SmallRows()), {});
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_EQ(scene->scenario_id, "s1");
  EXPECT_EQ(scene->map_name, "pittsburgh");
  EXPECT_EQ(scene->a2.map_id, std::optional<uint64_t>(99));
  EXPECT_EQ(scene->a2.slice_id, std::optional<std::string>("slice"));
  // linspace(1e9, 7e9, 61) / 1e9: 1.0, 1.1, ..., 7.0.
  ASSERT_EQ(scene->timestamps_seconds.size(), 61u);
  EXPECT_DOUBLE_EQ(scene->timestamps_seconds[0], 1.0);
  EXPECT_DOUBLE_EQ(scene->timestamps_seconds[30], 4.0);
  EXPECT_DOUBLE_EQ(scene->timestamps_seconds[60], 7.0);
  ASSERT_EQ(scene->tracks.size(), 2u);
  const RawTrack& seven = scene->tracks[0];
  EXPECT_EQ(seven.native_id, "7");
  EXPECT_EQ(seven.numeric_id, 7);
  EXPECT_EQ(seven.a2_category, A2TrackCategory::kFocalTrack);
  ASSERT_EQ(seven.states.size(), 61u);
  EXPECT_FALSE(seven.states[47].valid);
  EXPECT_EQ(seven.states[47].x, 0.0);
  EXPECT_TRUE(seven.states[48].valid);
  EXPECT_EQ(seven.states[48].x, 1.0);
  EXPECT_EQ(seven.states[48].y, 2.0);
  EXPECT_EQ(seven.states[48].heading, 0.5);
  EXPECT_EQ(seven.states[48].vx, 3.0);
  EXPECT_EQ(seven.states[48].vy, 4.0);
  EXPECT_FALSE(seven.states[50].valid);
  EXPECT_EQ(seven.states[60].x, -5.5);
  const RawTrack& av = scene->tracks[1];
  EXPECT_EQ(av.native_id, "AV");
  EXPECT_EQ(av.numeric_id, -1);
  EXPECT_EQ(av.type, AgentType::kBus);
  EXPECT_EQ(scene->focal_track_index, 0);
  EXPECT_EQ(scene->ego_track_index, 1);
}

TEST(RawSceneFromA2TableTest, OptionalColumnsMayBeAbsentOrNull) {
  std::vector<Row> rows = SmallRows();
  for (Row& row : rows) row.slice_id.reset();
  ParquetTable table = MakeTable(rows);
  table.columns.erase(table.columns.begin() + 16);  // map_id
  absl::StatusOr<RawScene> scene = RawSceneFromA2Table(table, {});
  ASSERT_TRUE(scene.ok()) << scene.status();
  EXPECT_FALSE(scene->a2.map_id.has_value());
  EXPECT_FALSE(scene->a2.slice_id.has_value());
}

TEST(RawSceneFromA2TableTest, ErrorsNameRowAndColumn) {
  std::vector<Row> duplicate = SmallRows();
  duplicate[4].timestep = 0;
  EXPECT_THAT(
      TableError(duplicate).message(),
      HasSubstr("row 4, column timestep: track AV timestep 0 appears again (first at row 3)"));
  std::vector<Row> out_of_range = SmallRows();
  out_of_range[2].timestep = 61;
  EXPECT_THAT(TableError(out_of_range).message(),
              HasSubstr("row 2, column timestep: 61 is not in [0, 61)"));
  std::vector<Row> negative = SmallRows();
  negative[3].timestep = -1;
  negative[3].observed = true;
  EXPECT_THAT(TableError(negative).message(), HasSubstr("row 3, column timestep"));
  std::vector<Row> city = SmallRows();
  city[3].city = "miami";
  EXPECT_THAT(TableError(city).message(),
              HasSubstr("table.parquet (scenario s1): row 3, column city"));
  std::vector<Row> scenario = SmallRows();
  scenario[1].scenario_id = "s2";
  EXPECT_THAT(TableError(scenario).message(), HasSubstr("row 1, column scenario_id"));
  std::vector<Row> map_id = SmallRows();
  map_id[4].map_id.reset();
  EXPECT_THAT(TableError(map_id).message(), HasSubstr("row 4, column map_id"));
  std::vector<Row> type = SmallRows();
  type[1].object_type = "pedestrian";
  EXPECT_THAT(TableError(type).message(),
              HasSubstr("row 1, column object_type: 'pedestrian' differs from 'vehicle'"));
  std::vector<Row> category = SmallRows();
  category[4].object_category = 0;
  EXPECT_THAT(TableError(category).message(), HasSubstr("row 4, column object_category"));
  std::vector<Row> observed = SmallRows();
  observed[2].observed = true;
  EXPECT_THAT(TableError(observed).message(),
              HasSubstr("row 2, column observed: true at timestep 60"));
  std::vector<Row> observed_current = SmallRows();
  observed_current[1].observed = false;
  EXPECT_THAT(TableError(observed_current).message(), HasSubstr("row 1, column observed"));
  std::vector<Row> null_position = SmallRows();
  null_position[3].position_y.reset();
  EXPECT_THAT(TableError(null_position).message(), HasSubstr("row 3, column position_y: null"));
  std::vector<Row> focal = SmallRows();
  for (Row& row : focal) row.focal_track_id = "8";
  EXPECT_THAT(TableError(focal).message(), HasSubstr("focal_track_id: '8' names no track"));
  std::vector<Row> steps = SmallRows();
  for (Row& row : steps) row.num_timestamps = 0;
  EXPECT_THAT(TableError(steps).message(), HasSubstr("num_timestamps: 0 is not in [1, 10000]"));
  std::vector<Row> short_scene = SmallRows();
  for (Row& row : short_scene) row.num_timestamps = 40;
  EXPECT_FALSE(TableError(short_scene).ok());
  std::vector<Row> backwards = SmallRows();
  for (Row& row : backwards) row.end_timestamp = 0.5e9;
  EXPECT_THAT(TableError(backwards).message(), HasSubstr("not strictly increasing"));
  EXPECT_THAT(TableError({}).message(), HasSubstr("table.parquet: no rows"));
}

TEST(RawSceneFromA2TableTest, MissingOrMistypedColumn) {
  ParquetTable missing = MakeTable(SmallRows());
  missing.columns.erase(missing.columns.begin() + 7);  // heading
  absl::StatusOr<RawScene> scene = RawSceneFromA2Table(missing, {});
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("heading"));
  ParquetTable mistyped = MakeTable(SmallRows());
  mistyped.columns[4] = MakeStringColumn("timestep", {"0", "1", "2", "3", "4"});
  scene = RawSceneFromA2Table(mistyped, {});
  ASSERT_FALSE(scene.ok());
  EXPECT_THAT(scene.status().message(), HasSubstr("timestep"));
}

}  // namespace
}  // namespace trajbench::argoverse2
