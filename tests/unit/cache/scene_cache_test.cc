#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "datasets/cache/column_codec.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/cache/scene_cache_writer.h"
#include "tests/unit/cache/scene_equality.h"
#include "tests/unit/cache/scene_fixtures.h"
#include "tests/unit/cache/wo_like_scene.h"

namespace trajbench::cache {
namespace {

using testing::FullScene;
using ::testing::HasSubstr;
using testing::MinimalScene;
using testing::SceneInputsEqual;
using testing::ScenesEqual;

constexpr double kHalfMillimetre = 0.5 * kMapQuantumMetres;

CacheHeader Header() {
  CacheHeader header;
  header.protocol = "trajbench-homogenize-1";
  header.task = "sim-agents";
  header.source = scene::DatasetId::kWaymo;
  header.split = "val";
  header.num_history_steps = 11;
  header.horizon_steps = 80;
  header.created_by = "scene_cache_test 0.1";
  return header;
}

// Scenes of different shapes: full, minimal, and WO-like ones.
std::vector<scene::Scene> Scenes() {
  std::vector<scene::Scene> scenes = {FullScene("a"), MinimalScene("b"), FullScene("c")};
  scenes.push_back(testing::WoLikeScene(8, "d"));
  scenes.push_back(MinimalScene("e"));
  return scenes;
}

void WriteCache(const std::string& path, const std::vector<scene::Scene>& scenes,
                const std::map<std::string, int64_t>& dropped = {}) {
  absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
      SceneCacheWriter::Create(path, Header());
  ASSERT_TRUE(writer.ok()) << writer.status();
  for (const scene::Scene& scene : scenes) ASSERT_TRUE((*writer)->Append(scene).ok());
  ASSERT_TRUE((*writer)->Finish(dropped).ok());
}

// Gives each test its own cache paths and removes them afterwards.
class SceneCacheTest : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const std::string& path : paths_) {
      std::filesystem::remove(path);
      std::filesystem::remove(path + ".tmp");
    }
  }

  std::string TempPath(const std::string& name) {
    const std::string path = ::testing::TempDir() + "trajbench_cache_" + name + ".tbc";
    std::filesystem::remove(path);
    std::filesystem::remove(path + ".tmp");
    paths_.push_back(path);
    return path;
  }

 private:
  std::vector<std::string> paths_;
};

TEST_F(SceneCacheTest, RoundTripsEveryScene) {
  const std::string path = TempPath("round_trip");
  const std::vector<scene::Scene> scenes = Scenes();
  WriteCache(path, scenes);
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  ASSERT_EQ((*reader)->size(), static_cast<int64_t>(scenes.size()));
  for (size_t i = 0; i < scenes.size(); ++i) {
    EXPECT_EQ((*reader)->scene_id(i), scenes[i].input.scene_id);
    const absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
    ASSERT_TRUE(scene.ok()) << scene.status();
    EXPECT_TRUE(ScenesEqual(scenes[i], *scene, kHalfMillimetre)) << "scene " << i;
    const absl::StatusOr<scene::SceneInput> input = (*reader)->ReadInput(i);
    ASSERT_TRUE(input.ok()) << input.status();
    EXPECT_TRUE(SceneInputsEqual(scenes[i].input, *input, kHalfMillimetre)) << "scene " << i;
  }
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST_F(SceneCacheTest, HeaderFieldsAndDropCountsSurvive) {
  const std::string path = TempPath("header");
  WriteCache(path, {FullScene("x"), MinimalScene("y")},
             {{"too_few_history_steps", 12}, {"no_target", 3}});
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  const CacheHeader& header = (*reader)->header();
  EXPECT_EQ(header.format_version, kCacheFormatVersion);
  EXPECT_EQ(header.protocol, "trajbench-homogenize-1");
  EXPECT_EQ(header.task, "sim-agents");
  EXPECT_EQ(header.source, scene::DatasetId::kWaymo);
  EXPECT_EQ(header.split, "val");
  EXPECT_EQ(header.num_history_steps, 11);
  EXPECT_EQ(header.horizon_steps, 80);
  EXPECT_EQ(header.num_scenes, 2);
  EXPECT_EQ(header.created_by, "scene_cache_test 0.1");
  const std::map<std::string, int64_t> dropped = {{"no_target", 3}, {"too_few_history_steps", 12}};
  EXPECT_EQ(header.dropped, dropped);
}

TEST_F(SceneCacheTest, WriterSetsVersionAndCountItself) {
  const std::string path = TempPath("writer_sets");
  CacheHeader header = Header();
  header.format_version = 99;
  header.num_scenes = 1234;
  absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer = SceneCacheWriter::Create(path, header);
  ASSERT_TRUE(writer.ok());
  EXPECT_EQ((*writer)->header().format_version, kCacheFormatVersion);
  ASSERT_TRUE((*writer)->Append(MinimalScene()).ok());
  EXPECT_EQ((*writer)->header().num_scenes, 1);
  ASSERT_TRUE((*writer)->Finish().ok());
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  EXPECT_EQ((*reader)->header().num_scenes, 1);
  EXPECT_TRUE((*reader)->header().dropped.empty());
}

TEST_F(SceneCacheTest, RandomAccessInAnyOrder) {
  const std::string path = TempPath("random_access");
  std::vector<scene::Scene> scenes;
  for (int i = 0; i < 12; ++i) {
    scenes.push_back(i % 3 == 0 ? MinimalScene("m" + std::to_string(i))
                                : FullScene("f" + std::to_string(i)));
    scenes.back().input.dt = 0.05 * (i + 1);  // tells the scenes apart
  }
  WriteCache(path, scenes);
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  std::vector<int> order(scenes.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::shuffle(order.begin(), order.end(), std::mt19937(4));
  order.push_back(order.front());  // a repeat read
  for (const int i : order) {
    const absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
    ASSERT_TRUE(scene.ok()) << scene.status();
    EXPECT_EQ(scene->input.dt, 0.05 * (i + 1));
    EXPECT_TRUE(ScenesEqual(scenes[i], *scene, kHalfMillimetre)) << "scene " << i;
  }
}

TEST_F(SceneCacheTest, ConcurrentReadsAgree) {
  const std::string path = TempPath("concurrent");
  const std::vector<scene::Scene> scenes = Scenes();
  WriteCache(path, scenes);
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  const SceneCacheReader& shared = **reader;
  std::vector<int> failures(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 5; ++round) {
        for (int64_t i = 0; i < shared.size(); ++i) {
          const int64_t index = (i + t) % shared.size();
          const absl::StatusOr<scene::Scene> scene = shared.Read(index);
          if (!scene.ok() || !ScenesEqual(scenes[index], *scene, kHalfMillimetre)) ++failures[t];
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(failures, std::vector<int>(4, 0));
}

TEST_F(SceneCacheTest, EmptyCacheIsValid) {
  const std::string path = TempPath("empty");
  WriteCache(path, {});
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok()) << reader.status();
  EXPECT_EQ((*reader)->size(), 0);
  EXPECT_EQ((*reader)->header().num_scenes, 0);
}

TEST_F(SceneCacheTest, IndexOutOfRangeFails) {
  const std::string path = TempPath("out_of_range");
  WriteCache(path, {MinimalScene()});
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  for (const int64_t i : {int64_t{-1}, int64_t{1}, int64_t{1} << 40}) {
    const absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.status().code(), absl::StatusCode::kOutOfRange);
    EXPECT_THAT(scene.status().message(), HasSubstr(path));
    EXPECT_EQ((*reader)->ReadInput(i).status().code(), absl::StatusCode::kOutOfRange);
  }
}

TEST_F(SceneCacheTest, InvalidAndRepeatedScenesAreRejectedAndTheWriterGoesOn) {
  const std::string path = TempPath("rejects");
  absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
      SceneCacheWriter::Create(path, Header());
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->Append(FullScene("s1")).ok());
  scene::Scene invalid = FullScene("s2");
  invalid.input.target_agents = {7};
  const absl::Status status = (*writer)->Append(invalid);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("scene 1"));
  EXPECT_THAT(status.message(), HasSubstr("target_agents"));
  const absl::Status repeated = (*writer)->Append(FullScene("s1"));
  EXPECT_EQ(repeated.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(repeated.message(), HasSubstr("'s1' is already in the cache"));
  ASSERT_TRUE((*writer)->Append(MinimalScene("s3")).ok());
  ASSERT_TRUE((*writer)->Finish().ok());
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  ASSERT_EQ((*reader)->size(), 2);
  EXPECT_EQ((*reader)->scene_id(1), "s3");
}

TEST_F(SceneCacheTest, UnfinishedWriterLeavesNoCache) {
  const std::string path = TempPath("unfinished");
  {
    absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
        SceneCacheWriter::Create(path, Header());
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append(FullScene()).ok());
    EXPECT_TRUE(std::filesystem::exists(path + ".tmp"));
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_EQ(SceneCacheReader::Open(path).status().code(), absl::StatusCode::kNotFound);
}

TEST_F(SceneCacheTest, UnfinishedWriterKeepsAnOlderCache) {
  const std::string path = TempPath("keeps_older");
  WriteCache(path, {MinimalScene("old")});
  {
    absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
        SceneCacheWriter::Create(path, Header());
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append(FullScene("new")).ok());
  }
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(path);
  ASSERT_TRUE(reader.ok());
  ASSERT_EQ((*reader)->size(), 1);
  EXPECT_EQ((*reader)->scene_id(0), "old");
}

TEST_F(SceneCacheTest, CallsAfterFinishFail) {
  const std::string path = TempPath("after_finish");
  absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
      SceneCacheWriter::Create(path, Header());
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->Finish().ok());
  EXPECT_EQ((*writer)->Append(MinimalScene()).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ((*writer)->Finish().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_TRUE(SceneCacheReader::Open(path).ok());
}

TEST_F(SceneCacheTest, CreateInAMissingDirectoryFails) {
  const absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
      SceneCacheWriter::Create("/nonexistent-dir-trajbench/x.tbc", Header());
  ASSERT_FALSE(writer.ok());
  EXPECT_THAT(writer.status().message(), HasSubstr("/nonexistent-dir-trajbench/x.tbc"));
}

}  // namespace
}  // namespace trajbench::cache
