#include "datasets/scene/raw_sources.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace trajbench::scene {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

class RawSourcesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("trajbench_raw_sources_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string Touch(const fs::path& relative) {
    const fs::path path = root_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "x";
    return path.string();
  }

  fs::path root_;
};

TEST(WoShardNameTest, RecognisesShardNames) {
  EXPECT_TRUE(IsWoShardName("/d/validation.tfrecord-00000-of-00150"));
  EXPECT_TRUE(IsWoShardName("motion_data_one_scenario.tfrecord"));
  EXPECT_FALSE(IsWoShardName("/d/a.tfrecords"));
  EXPECT_FALSE(IsWoShardName("/d.tfrecord/scenario_1.parquet"));
  EXPECT_FALSE(IsWoShardName("submission.binproto"));
}

TEST_F(RawSourcesTest, FindsScenarioDirsAndShardsSorted) {
  Touch("a2/b/scenario_b.parquet");
  Touch("a2/a/scenario_a.parquet");
  Touch("a2/a/log_map_archive_a.json");
  Touch("wo/validation.tfrecord-00001-of-00002");
  Touch("wo/validation.tfrecord-00000-of-00002");
  Touch("wo/readme.txt");
  absl::StatusOr<RawSources> sources = FindRawSources({root_.string()});
  ASSERT_TRUE(sources.ok()) << sources.status();
  EXPECT_THAT(sources->a2_scenario_dirs,
              ElementsAre((root_ / "a2/a").string(), (root_ / "a2/b").string()));
  EXPECT_THAT(sources->wo_shards,
              ElementsAre((root_ / "wo/validation.tfrecord-00000-of-00002").string(),
                          (root_ / "wo/validation.tfrecord-00001-of-00002").string()));
}

TEST_F(RawSourcesTest, AcceptsAScenarioDirAndAShardDirectly) {
  Touch("s/scenario_s.parquet");
  const std::string shard = Touch("x.tfrecord");
  absl::StatusOr<RawSources> sources = FindRawSources({(root_ / "s").string(), shard});
  ASSERT_TRUE(sources.ok()) << sources.status();
  EXPECT_THAT(sources->a2_scenario_dirs, ElementsAre((root_ / "s").string()));
  EXPECT_THAT(sources->wo_shards, ElementsAre(shard));
}

TEST_F(RawSourcesTest, OverlappingPathsNameEachSceneOnce) {
  Touch("a2/a/scenario_a.parquet");
  Touch("a2/b/scenario_b.parquet");
  absl::StatusOr<RawSources> sources = FindRawSources(
      {(root_ / "a2").string(), (root_ / "a2/a").string(), (root_ / "a2/./b").string()});
  ASSERT_TRUE(sources.ok()) << sources.status();
  EXPECT_THAT(sources->a2_scenario_dirs,
              ElementsAre((root_ / "a2/a").string(), (root_ / "a2/b").string()));
}

TEST_F(RawSourcesTest, MissingPathIsNamed) {
  const std::string missing = (root_ / "nothing").string();
  absl::StatusOr<RawSources> sources = FindRawSources({missing});
  ASSERT_FALSE(sources.ok());
  EXPECT_EQ(sources.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(sources.status().message()), HasSubstr(missing));
}

TEST_F(RawSourcesTest, DirectoryWithoutDataIsAnError) {
  Touch("empty/notes.txt");
  absl::StatusOr<RawSources> sources = FindRawSources({(root_ / "empty").string()});
  ASSERT_FALSE(sources.ok());
  EXPECT_THAT(std::string(sources.status().message()), HasSubstr("no A2 scenario directory"));
}

TEST_F(RawSourcesTest, OtherRegularFileIsRefused) {
  const std::string file = Touch("scenario.csv");
  absl::StatusOr<RawSources> sources = FindRawSources({file});
  ASSERT_FALSE(sources.ok());
  EXPECT_THAT(std::string(sources.status().message()), HasSubstr(file));
}

}  // namespace
}  // namespace trajbench::scene
