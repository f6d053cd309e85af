#include "datasets/waymo/scenario_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/tfrecord_writer.h"
#include "tests/unit/waymo/raw_scene_equality.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {
namespace {

using ::testing::HasSubstr;

constexpr char kScenarioFile[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

// A small valid WO RawScene whose values differ with `seed`.
scene::RawScene SmallScene(int seed) {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = "scene-" + std::to_string(seed);
  raw.timestamps_seconds = {0.0, 0.1};
  raw.current_step = 1;
  scene::RawTrack& track = raw.tracks.emplace_back();
  track.native_id = std::to_string(seed);
  track.numeric_id = seed;
  track.native_type = "TYPE_CYCLIST";
  track.type = scene::AgentType::kCyclist;
  track.states.resize(2);
  track.states[1].valid = true;
  track.states[1].x = seed + 0.5;
  track.states[1].heading = -0.25;
  raw.ego_track_index = 0;
  raw.map.crosswalks.push_back({seed * 10, {Eigen::Vector3d(1, 2, 3)}});
  return raw;
}

TEST(ReadWoScenarioFileTest, ReadsTheRealScenarioToTheReferenceChecks) {
  if (!std::filesystem::exists(kScenarioFile)) GTEST_SKIP() << "missing " << kScenarioFile;
  const absl::StatusOr<std::vector<scene::RawScene>> scenes = ReadWoScenarioFile(kScenarioFile);
  ASSERT_TRUE(scenes.ok()) << scenes.status();
  ASSERT_EQ(scenes->size(), 1u);
  const scene::RawScene& raw = (*scenes)[0];
  EXPECT_EQ(raw.scenario_id, "637f20cafde22ff8");
  EXPECT_EQ(raw.timestamps_seconds.size(), 91u);
  EXPECT_EQ(raw.current_step, 10);
  EXPECT_EQ(raw.ego_track_index, 82);
  ASSERT_EQ(raw.tracks.size(), 83u);
  int vehicles = 0, pedestrians = 0, cyclists = 0, states = 0, valid = 0;
  double sum_x = 0.0, sum_y = 0.0;
  for (const scene::RawTrack& track : raw.tracks) {
    vehicles += track.type == scene::AgentType::kVehicle;
    pedestrians += track.type == scene::AgentType::kPedestrian;
    cyclists += track.type == scene::AgentType::kCyclist;
    for (const scene::RawState& state : track.states) {
      ++states;
      if (!state.valid) continue;
      ++valid;
      sum_x += state.x;
      sum_y += state.y;
    }
  }
  EXPECT_EQ(vehicles, 70);
  EXPECT_EQ(pedestrians, 10);
  EXPECT_EQ(cyclists, 3);
  EXPECT_EQ(states, 7553);
  EXPECT_EQ(valid, 4596);
  EXPECT_NEAR(sum_x, -35816322.643835, 1e-6);
  EXPECT_NEAR(sum_y, -30788109.683585, 1e-6);
  ASSERT_EQ(raw.tracks_to_predict.size(), 3u);
  EXPECT_EQ(raw.tracks_to_predict[0].track_index, 72);
  EXPECT_EQ(raw.tracks_to_predict[1].track_index, 43);
  EXPECT_EQ(raw.tracks_to_predict[2].track_index, 42);
  EXPECT_EQ(raw.map.lanes.size(), 199u);
  EXPECT_EQ(raw.map.road_lines.size(), 59u);
  EXPECT_EQ(raw.map.road_edges.size(), 28u);
  EXPECT_EQ(raw.map.stop_signs.size(), 8u);
  EXPECT_EQ(raw.map.crosswalks.size(), 4u);
  EXPECT_EQ(raw.map.speed_bumps.size(), 3u);
  EXPECT_EQ(raw.map.driveways.size(), 0u);
  EXPECT_EQ(raw.dynamic_map_states.size(), 91u);
}

TEST(ReadWoScenarioFileTest, RealSceneRoundTripsThroughScenarioBytes) {
  if (!std::filesystem::exists(kScenarioFile)) GTEST_SKIP() << "missing " << kScenarioFile;
  const absl::StatusOr<std::vector<scene::RawScene>> scenes = ReadWoScenarioFile(kScenarioFile);
  ASSERT_TRUE(scenes.ok()) << scenes.status();
  Scenario parsed;
  ASSERT_TRUE(parsed.ParseFromString(ScenarioFromRawScene((*scenes)[0]).SerializeAsString()));
  const absl::StatusOr<scene::RawScene> again = RawSceneFromScenario(parsed);
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectRawScenesEqual(*again, (*scenes)[0]);
}

TEST(WriteWoScenarioFileTest, WritesAShardThatReadsBack) {
  const std::string path = TempPath("scenario_file_test_shard.tfrecord");
  const std::vector<scene::RawScene> scenes = {SmallScene(1), SmallScene(2), SmallScene(3)};
  ASSERT_TRUE(WriteWoScenarioFile(scenes, path).ok());

  absl::StatusOr<WoScenarioFileReader> reader = WoScenarioFileReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  for (const scene::RawScene& expected : scenes) {
    scene::RawScene raw;
    const absl::StatusOr<bool> more = reader->Next(&raw);
    ASSERT_TRUE(more.ok()) << more.status();
    ASSERT_TRUE(*more);
    ExpectRawScenesEqual(raw, expected);
  }
  scene::RawScene raw;
  const absl::StatusOr<bool> end = reader->Next(&raw);
  ASSERT_TRUE(end.ok()) << end.status();
  EXPECT_FALSE(*end);

  const absl::StatusOr<std::vector<scene::RawScene>> all = ReadWoScenarioFile(path);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_EQ(all->size(), 3u);
  EXPECT_EQ((*all)[2].scenario_id, "scene-3");
}

TEST(ReadWoScenarioFileTest, NamesFileAndOffsetOfARecordThatIsNotAScenario) {
  const std::string path = TempPath("scenario_file_test_corrupt.tfrecord");
  const std::string good = ScenarioFromRawScene(SmallScene(1)).SerializeAsString();
  {
    absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE(writer->Write(good).ok());
    // Tag of field 2 (tracks, length-delimited) with a length beyond the data.
    ASSERT_TRUE(writer->Write(std::string("\x12\x7f\x01", 3)).ok());
    ASSERT_TRUE(writer->Close().ok());
  }
  absl::StatusOr<WoScenarioFileReader> reader = WoScenarioFileReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  scene::RawScene raw;
  ASSERT_TRUE(reader->Next(&raw).value_or(false));
  const absl::StatusOr<bool> bad = reader->Next(&raw);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kDataLoss);
  const std::string offset = std::to_string(good.size() + 16);
  EXPECT_THAT(std::string(bad.status().message()),
              HasSubstr(path + ": record at offset " + offset + " (3 bytes) does not parse"));
  EXPECT_EQ(reader->Next(&raw).status(), bad.status());

  const absl::StatusOr<std::vector<scene::RawScene>> all = ReadWoScenarioFile(path);
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.status(), bad.status());
}

TEST(ReadWoScenarioFileTest, NamesFileAndOffsetOfAnInvalidScenario) {
  const std::string path = TempPath("scenario_file_test_invalid.tfrecord");
  Scenario scenario = ScenarioFromRawScene(SmallScene(1));
  scenario.set_sdc_track_index(4);
  {
    absl::StatusOr<TfRecordWriter> writer = TfRecordWriter::Create(path);
    ASSERT_TRUE(writer.ok()) << writer.status();
    ASSERT_TRUE(writer->Write(scenario.SerializeAsString()).ok());
    ASSERT_TRUE(writer->Close().ok());
  }
  const absl::StatusOr<std::vector<scene::RawScene>> all = ReadWoScenarioFile(path);
  ASSERT_FALSE(all.ok());
  EXPECT_EQ(all.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(all.status().message()),
              HasSubstr(path + ": record at offset 0: WO scenario 'scene-1': sdc_track_index 4"));
}

TEST(ReadWoScenarioFileTest, ReportsAMissingFile) {
  const absl::StatusOr<std::vector<scene::RawScene>> all =
      ReadWoScenarioFile(TempPath("scenario_file_test_absent.tfrecord"));
  ASSERT_FALSE(all.ok());
  EXPECT_THAT(std::string(all.status().message()), HasSubstr("scenario_file_test_absent"));
}

}  // namespace
}  // namespace trajbench::waymo
