#include "clients/cli/import_pipeline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "datasets/cache/scene_cache_reader.h"
#include "datasets/synthetic/dataset_writer.h"

namespace trajbench::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string FileBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

class ImportPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("trajbench_import_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string Synthesize(synthetic::Domain domain, int64_t scenes) {
    synthetic::SyntheticOptions options;
    options.domain = domain;
    options.seed = 7;
    const std::string dir = (root_ / synthetic::DomainName(domain)).string();
    const absl::Status status = synthetic::WriteSyntheticDataset(options, scenes, dir);
    EXPECT_TRUE(status.ok()) << status;
    return dir;
  }

  ImportOptions Options(scene::DatasetId dataset, const std::string& raw, const std::string& out) {
    ImportOptions options;
    options.dataset = dataset;
    options.raw_paths = {raw};
    options.out = (root_ / out).string();
    return options;
  }

  fs::path root_;
};

TEST_F(ImportPipelineTest, WoMarginalCountsEveryScene) {
  const std::string raw = Synthesize(synthetic::Domain::kWo, 12);
  ImportOptions options = Options(scene::DatasetId::kWaymo, raw, "wo.cache");
  int64_t last_progress = 0;
  absl::StatusOr<ImportSummary> summary =
      RunImport(options, [&](int64_t done, int64_t) { last_progress = done; });
  ASSERT_TRUE(summary.ok()) << summary.status();
  const homogenize::HomogenizeReport& report = summary->report;
  EXPECT_EQ(report.scenes_in, 12);
  EXPECT_EQ(last_progress, 12);
  int64_t dropped = 0;
  for (const auto& [reason, n] : report.dropped) dropped += n;
  EXPECT_EQ(report.scenes_out + dropped, 12);
  EXPECT_GT(report.scenes_out, 0);

  absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
      cache::SceneCacheReader::Open(options.out);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_EQ((*reader)->size(), report.scenes_out);
  EXPECT_EQ((*reader)->header().task, "marginal");
  EXPECT_EQ((*reader)->header().horizon_steps, 41);  // the WO default
  EXPECT_EQ((*reader)->header().num_history_steps, 50);
  EXPECT_EQ((*reader)->header().dropped, report.dropped);
  for (int64_t i = 0; i < (*reader)->size(); ++i) {
    absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
    ASSERT_TRUE(scene.ok()) << scene.status();
    EXPECT_EQ(scene->input.num_history_steps, 50);
    EXPECT_EQ(scene->truth.num_future_steps, 41);
    EXPECT_EQ(scene->input.target_agents.size(), 1u);
  }
}

TEST_F(ImportPipelineTest, ThreadCountDoesNotChangeTheCache) {
  const std::string raw = Synthesize(synthetic::Domain::kA2, 6);
  ImportOptions one = Options(scene::DatasetId::kArgoverse2, raw, "one.cache");
  one.homogenize.task = homogenize::Task::kJoint;
  one.homogenize.horizon_steps = 41;
  ImportOptions two = one;
  two.out = (root_ / "two.cache").string();
  two.threads = 2;
  ASSERT_TRUE(RunImport(one).ok());
  absl::StatusOr<ImportSummary> summary = RunImport(two);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_EQ(summary->report.scenes_in, 6);
  EXPECT_EQ(summary->report.scenes_out, 6);  // every A2 scene has scored tracks
  EXPECT_EQ(FileBytes(one.out), FileBytes(two.out));
}

TEST_F(ImportPipelineTest, InvalidSceneFailsAndLeavesNoCache) {
  const std::string raw = Synthesize(synthetic::Domain::kA2, 2);
  // A copy of one generated scenario whose parquet file is cut in half.
  const fs::path original = *fs::directory_iterator(raw);
  const fs::path broken = fs::path(raw) / "zz_broken";
  fs::copy(original, broken);
  std::string parquet_name;
  for (const fs::directory_entry& entry : fs::directory_iterator(broken)) {
    if (entry.path().extension() == ".parquet") parquet_name = entry.path().filename().string();
  }
  ASSERT_FALSE(parquet_name.empty());
  fs::resize_file(broken / parquet_name, fs::file_size(broken / parquet_name) / 2);
  ImportOptions options = Options(scene::DatasetId::kArgoverse2, raw, "a2.cache");
  absl::StatusOr<ImportSummary> summary = RunImport(options);
  ASSERT_FALSE(summary.ok());
  EXPECT_THAT(std::string(summary.status().message()), HasSubstr("zz_broken/" + parquet_name));
  EXPECT_FALSE(fs::exists(options.out));

  options.skip_invalid = true;
  int skipped = 0;
  summary = RunImport(options, {}, [&](const absl::Status&) { ++skipped; });
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_EQ(skipped, 1);
  EXPECT_EQ(summary->report.scenes_in, 3);
  EXPECT_EQ(summary->report.dropped.at("invalid_input"), 1);
  EXPECT_EQ(summary->report.scenes_out, 2);
  EXPECT_TRUE(fs::exists(options.out));
}

TEST_F(ImportPipelineTest, BrokenWoShardFailsOrLosesOnlyItsTail) {
  const std::string raw = Synthesize(synthetic::Domain::kWo, 4);
  const fs::path shard = *fs::directory_iterator(raw);
  // Flip one byte near the end: the last record's data CRC no longer matches.
  std::string bytes = FileBytes(shard.string());
  bytes[bytes.size() - 10] ^= 0x55;
  std::ofstream(shard, std::ios::binary | std::ios::trunc) << bytes;
  ImportOptions options = Options(scene::DatasetId::kWaymo, raw, "wo.cache");
  absl::StatusOr<ImportSummary> summary = RunImport(options);
  ASSERT_FALSE(summary.ok());
  EXPECT_THAT(std::string(summary.status().message()), HasSubstr(shard.filename().string()));
  EXPECT_FALSE(fs::exists(options.out));

  options.skip_invalid = true;
  summary = RunImport(options);
  ASSERT_TRUE(summary.ok()) << summary.status();
  EXPECT_EQ(summary->report.scenes_in, 4);  // three records read, then the broken one
  EXPECT_EQ(summary->report.dropped.at("invalid_input"), 1);
}

TEST_F(ImportPipelineTest, WrongDatasetForTheFilesIsNamed) {
  const std::string raw = Synthesize(synthetic::Domain::kA2, 1);
  absl::StatusOr<ImportSummary> summary =
      RunImport(Options(scene::DatasetId::kWaymo, raw, "x.cache"));
  ASSERT_FALSE(summary.ok());
  EXPECT_THAT(std::string(summary.status().message()), HasSubstr("no WO"));
}

}  // namespace
}  // namespace trajbench::cli
