#include "clients/cli/inspect_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace trajbench::cli {
namespace {

// Check values of the real sample files: ../shared/reference/argoverse2.md and waymo.md.
constexpr char kA2Dir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";
constexpr char kWoScenario[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";
constexpr char kWoSubmission[] = "../shared/data/wo/test_submission.binproto";

int64_t SumOf(const nlohmann::json& counts) {
  int64_t sum = 0;
  for (const auto& [key, value] : counts.items()) sum += value.get<int64_t>();
  return sum;
}

TEST(InspectTest, A2SampleScenario) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: " << kA2Dir << " is absent";
  absl::StatusOr<SceneSummary> summary = InspectPaths({kA2Dir});
  ASSERT_TRUE(summary.ok()) << summary.status();
  const nlohmann::json json = SummaryToJson(*summary);
  EXPECT_EQ(json["kind"], "a2_scenario");
  EXPECT_EQ(json["scenes"], 1);
  EXPECT_EQ(json["tracks"], 58);
  EXPECT_EQ(json["tracks_by_type"], (nlohmann::json{{"vehicle", 32},
                                                    {"pedestrian", 12},
                                                    {"static", 8},
                                                    {"riderless_bicycle", 4},
                                                    {"background", 2}}));
  EXPECT_EQ(json["valid_states"], 2434);  // one row per valid state
  EXPECT_EQ(json["targets"], 2);          // one scored + one focal track
  const nlohmann::json& map = json["map_elements_by_type"];
  EXPECT_EQ(SumOf(map) - map.value("crosswalk", 0) - map.value("drivable_area", 0), 71);
  EXPECT_EQ(map["crosswalk"], 6);
  EXPECT_EQ(map["drivable_area"], 2);
  EXPECT_EQ(json["scenario_ids"], (nlohmann::json{"0a1e6f0a-1817-4a98-b02e-db8c9327d151"}));
}

TEST(InspectTest, WoSampleScenario) {
  if (!std::filesystem::exists(kWoScenario)) {
    GTEST_SKIP() << "skipped: " << kWoScenario << " is absent";
  }
  absl::StatusOr<SceneSummary> summary = InspectPaths({kWoScenario});
  ASSERT_TRUE(summary.ok()) << summary.status();
  const nlohmann::json json = SummaryToJson(*summary);
  EXPECT_EQ(json["kind"], "wo_scenario");
  EXPECT_EQ(json["scenes"], 1);
  EXPECT_EQ(json["tracks"], 83);
  EXPECT_EQ(json["tracks_by_type"],
            (nlohmann::json{{"vehicle", 70}, {"pedestrian", 10}, {"cyclist", 3}}));
  EXPECT_EQ(json["valid_states"], 4596);
  EXPECT_EQ(json["targets"], 3);
  const nlohmann::json& map = json["map_elements_by_type"];
  EXPECT_EQ(map["road_line"], 59);
  EXPECT_EQ(map["road_edge"], 28);
  EXPECT_EQ(map["stop_sign"], 8);
  EXPECT_EQ(map["crosswalk"], 4);
  EXPECT_EQ(map["speed_bump"], 3);
  EXPECT_EQ(SumOf(map), 301);  // 199 lanes + the kinds above
  EXPECT_EQ(json["scenario_ids"], (nlohmann::json{"637f20cafde22ff8"}));
}

TEST(InspectTest, WoSimAgentsSubmission) {
  if (!std::filesystem::exists(kWoSubmission)) {
    GTEST_SKIP() << "skipped: " << kWoSubmission << " is absent";
  }
  absl::StatusOr<SceneSummary> summary = InspectPaths({kWoSubmission});
  ASSERT_TRUE(summary.ok()) << summary.status();
  const nlohmann::json json = SummaryToJson(*summary);
  EXPECT_EQ(json["kind"], "wo_sim_agents_submission");
  EXPECT_EQ(json["scenes"], 1);
  EXPECT_EQ(json["rollouts"], 32);
  EXPECT_EQ(json["tracks"], 50);
  EXPECT_EQ(json["scenario_ids"], (nlohmann::json{"637f20cafde22ff8"}));
}

TEST(InspectTest, PathsAreSummedAcrossKinds) {
  if (!std::filesystem::exists(kA2Dir) || !std::filesystem::exists(kWoScenario)) {
    GTEST_SKIP() << "skipped: the A2 or WO sample is absent";
  }
  absl::StatusOr<SceneSummary> summary = InspectPaths({kA2Dir, kWoScenario});
  ASSERT_TRUE(summary.ok()) << summary.status();
  const nlohmann::json json = SummaryToJson(*summary);
  EXPECT_EQ(json["kind"], "a2_scenario+wo_scenario");
  EXPECT_EQ(json["scenes"], 2);
  EXPECT_EQ(json["tracks"], 58 + 83);
}

TEST(InspectTest, UnreadableFileIsNamed) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "trajbench_inspect_garbage.bin").string();
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    ASSERT_NE(file, nullptr);
    std::fputs("not a trajbench file", file);
    std::fclose(file);
  }
  absl::StatusOr<SceneSummary> summary = InspectPaths({path});
  std::filesystem::remove(path);
  ASSERT_FALSE(summary.ok());
  EXPECT_THAT(std::string(summary.status().message()), ::testing::HasSubstr(path));
}

}  // namespace
}  // namespace trajbench::cli
