#include "datasets/waymo/scenario_index.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/tfrecord_format.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {
namespace {

using ::testing::HasSubstr;

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

// A small valid WO RawScene named `scenario_id`, with one cyclist whose x is `x`.
scene::RawScene SmallScene(const std::string& scenario_id, double x) {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = scenario_id;
  raw.timestamps_seconds = {0.0, 0.1};
  raw.current_step = 1;
  scene::RawTrack& track = raw.tracks.emplace_back();
  track.native_id = "3";
  track.numeric_id = 3;
  track.native_type = "TYPE_CYCLIST";
  track.type = scene::AgentType::kCyclist;
  track.states.resize(2);
  track.states[1].valid = true;
  track.states[1].x = x;
  raw.ego_track_index = 0;
  return raw;
}

// Bytes of the TFRecord record holding `raw`: the data plus kTfRecordOverheadBytes of framing.
uint64_t RecordBytes(const scene::RawScene& raw) {
  return ScenarioFromRawScene(raw).ByteSizeLong() + kTfRecordOverheadBytes;
}

TEST(ScenarioIndexTest, RecordsOffsetsAndReadsScenesBack) {
  const std::string first_shard = TempPath("index_shard_a.tfrecord");
  const std::string second_shard = TempPath("index_shard_b.tfrecord");
  const std::vector<scene::RawScene> first = {SmallScene("s1", 1.5), SmallScene("s2", 2.5)};
  const std::vector<scene::RawScene> second = {SmallScene("s3", 3.5)};
  ASSERT_TRUE(WriteWoScenarioFile(first, first_shard).ok());
  ASSERT_TRUE(WriteWoScenarioFile(second, second_shard).ok());
  std::vector<int64_t> progress;
  absl::StatusOr<ScenarioIndex> index = ScenarioIndex::Build(
      {first_shard, second_shard}, [&](int64_t done, int64_t) { progress.push_back(done); });
  ASSERT_TRUE(index.ok()) << index.status();
  EXPECT_EQ(index->size(), 3);
  EXPECT_EQ(progress, (std::vector<int64_t>{1, 2}));
  // Records lie back to back: s1 at 0, s2 right after the N1 + 16 bytes of s1; s3 opens its shard.
  const ScenarioLocation* s1 = index->Find("s1");
  const ScenarioLocation* s2 = index->Find("s2");
  const ScenarioLocation* s3 = index->Find("s3");
  ASSERT_NE(s1, nullptr);
  ASSERT_NE(s2, nullptr);
  ASSERT_NE(s3, nullptr);
  EXPECT_EQ(s1->shard, first_shard);
  EXPECT_EQ(s1->offset, 0u);
  EXPECT_EQ(s2->shard, first_shard);
  EXPECT_EQ(s2->offset, RecordBytes(first[0]));
  EXPECT_EQ(s3->shard, second_shard);
  EXPECT_EQ(s3->offset, 0u);
  EXPECT_EQ(index->Find("s4"), nullptr);

  absl::StatusOr<scene::RawScene> read = index->Read("s2");
  ASSERT_TRUE(read.ok()) << read.status();
  EXPECT_EQ(read->scenario_id, "s2");
  ASSERT_EQ(read->tracks.size(), 1u);
  EXPECT_EQ(read->tracks[0].states[1].x, 2.5);
  absl::StatusOr<scene::RawScene> missing = index->Read("s4");
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("s4"));
  std::remove(first_shard.c_str());
  std::remove(second_shard.c_str());
}

TEST(ScenarioIndexTest, DuplicateScenarioNamesBothPlaces) {
  const std::string first_shard = TempPath("index_dup_a.tfrecord");
  const std::string second_shard = TempPath("index_dup_b.tfrecord");
  const scene::RawScene other = SmallScene("other", 0.5);
  ASSERT_TRUE(WriteWoScenarioFile({other, SmallScene("twice", 1.0)}, first_shard).ok());
  ASSERT_TRUE(WriteWoScenarioFile({SmallScene("twice", 2.0)}, second_shard).ok());
  absl::StatusOr<ScenarioIndex> index = ScenarioIndex::Build({first_shard, second_shard});
  ASSERT_FALSE(index.ok());
  EXPECT_EQ(index.status().code(), absl::StatusCode::kInvalidArgument);
  const std::string message(index.status().message());
  EXPECT_THAT(message, HasSubstr("twice"));
  // First place: after the record of "other"; second place: the start of the second shard.
  EXPECT_THAT(message,
              HasSubstr(first_shard + ": record at offset " + std::to_string(RecordBytes(other))));
  EXPECT_THAT(message, HasSubstr(second_shard + ": record at offset 0"));
  std::remove(first_shard.c_str());
  std::remove(second_shard.c_str());
}

TEST(ReadTfRecordAtTest, DataCrcMismatchIsDataLoss) {
  const std::string shard = TempPath("index_corrupt.tfrecord");
  const scene::RawScene raw = SmallScene("s1", 1.5);
  ASSERT_TRUE(WriteWoScenarioFile({raw}, shard).ok());
  {
    // Flip the first data byte (just after the 12-byte header).
    std::fstream file(shard, std::ios::binary | std::ios::in | std::ios::out);
    file.seekg(kTfRecordHeaderBytes);
    const char byte = static_cast<char>(file.get());
    file.seekp(kTfRecordHeaderBytes);
    file.put(static_cast<char>(byte ^ 0x01));
  }
  absl::StatusOr<std::string> record = ReadTfRecordAt(shard, 0);
  ASSERT_FALSE(record.ok());
  EXPECT_EQ(record.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(record.status().message()), HasSubstr("data CRC mismatch"));
  EXPECT_THAT(std::string(record.status().message()), HasSubstr(shard));
  // An offset where no record fits.
  absl::StatusOr<std::string> past_end = ReadTfRecordAt(shard, RecordBytes(raw));
  EXPECT_EQ(past_end.status().code(), absl::StatusCode::kDataLoss);
  std::remove(shard.c_str());
}

}  // namespace
}  // namespace trajbench::waymo
