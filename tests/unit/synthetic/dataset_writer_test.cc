#include "datasets/synthetic/dataset_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/waymo/scenario_file.h"
#include "tests/unit/synthetic/scene_checks.h"

namespace trajbench::synthetic {
namespace {

namespace fs = std::filesystem;

std::string TempDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / absl::StrCat("trajbench_synthetic_", name, "_", getpid());
  fs::remove_all(dir);
  return dir.string();
}

TEST(DatasetWriterTest, ShardNames) {
  EXPECT_EQ(WoShardName(0, 1), "validation.tfrecord-00000-of-00001");
  EXPECT_EQ(WoShardName(3, 12), "validation.tfrecord-00003-of-00012");
}

TEST(DatasetWriterTest, A2RoundTripThroughTheNativeFiles) {
  SyntheticOptions options;
  options.domain = Domain::kA2;
  const std::string dir = TempDir("a2");
  std::vector<std::pair<int64_t, int64_t>> calls;
  const absl::Status status =
      WriteSyntheticDataset(options, 3, dir, [&](int64_t done, int64_t total) {
        calls.push_back({done, total});
      });
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_EQ(calls, (std::vector<std::pair<int64_t, int64_t>>{{1, 3}, {2, 3}, {3, 3}}));
  for (int64_t i = 0; i < 3; ++i) {
    absl::StatusOr<scene::RawScene> generated = GenerateScene(options, i);
    ASSERT_TRUE(generated.ok()) << generated.status();
    const std::string scenario_dir = (fs::path(dir) / generated->scenario_id).string();
    ASSERT_TRUE(fs::exists(fs::path(scenario_dir) /
                           absl::StrCat("scenario_", generated->scenario_id, ".parquet")));
    ASSERT_TRUE(fs::exists(fs::path(scenario_dir) /
                           absl::StrCat("log_map_archive_", generated->scenario_id, ".json")));
    absl::StatusOr<scene::RawScene> read = argoverse2::ReadA2ScenarioDir(scenario_dir);
    ASSERT_TRUE(read.ok()) << read.status();
    // A2 stores every value as a double: the scene comes back exactly.
    checks::ExpectScenesNear(*generated, *read, 0.0);
  }
  fs::remove_all(dir);
}

TEST(DatasetWriterTest, WoRoundTripThroughTheNativeFiles) {
  SyntheticOptions options;
  options.domain = Domain::kWo;
  options.seed = 4;
  const std::string dir = TempDir("wo");
  ASSERT_TRUE(WriteSyntheticDataset(options, 3, dir).ok());
  const std::string shard = (fs::path(dir) / "validation.tfrecord-00000-of-00001").string();
  absl::StatusOr<std::vector<scene::RawScene>> read = waymo::ReadWoScenarioFile(shard);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->size(), 3u);
  for (int64_t i = 0; i < 3; ++i) {
    absl::StatusOr<scene::RawScene> generated = GenerateScene(options, i);
    ASSERT_TRUE(generated.ok()) << generated.status();
    // WO keeps heading, velocity and box sizes as float32 (the generator already rounds them).
    checks::ExpectScenesNear(*generated, (*read)[i], 1e-6);
  }
  fs::remove_all(dir);
}

TEST(DatasetWriterTest, WoShardsHoldAtMostOneHundredScenes) {
  SyntheticOptions options;
  options.domain = Domain::kWo;
  const std::string dir = TempDir("wo_shards");
  ASSERT_TRUE(WriteSyntheticDataset(options, 101, dir).ok());
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"validation.tfrecord-00000-of-00002",
                                          "validation.tfrecord-00001-of-00002"}));
  absl::StatusOr<std::vector<scene::RawScene>> second =
      waymo::ReadWoScenarioFile((fs::path(dir) / "validation.tfrecord-00001-of-00002").string());
  ASSERT_TRUE(second.ok()) << second.status();
  ASSERT_EQ(second->size(), 1u);
  absl::StatusOr<scene::RawScene> last = GenerateScene(options, 100);
  ASSERT_TRUE(last.ok());
  EXPECT_EQ((*second)[0].scenario_id, last->scenario_id);
  fs::remove_all(dir);
}

TEST(DatasetWriterTest, NegativeCountIsAnError) {
  EXPECT_EQ(WriteSyntheticDataset({}, -1, TempDir("negative")).code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::synthetic
