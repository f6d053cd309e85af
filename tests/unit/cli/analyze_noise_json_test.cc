#include "clients/cli/analyze_noise_json.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::cli {
namespace {

// Defaults distinct from every value set below, so that an override is visible.
synthetic::SyntheticNoise Defaults() {
  synthetic::SyntheticNoise noise;
  noise.ego = {0.5, 0.1};
  noise.non_ego = {0.5, 0.5, 0.5, 0.5, 0.5};
  return noise;
}

void ExpectErrorNames(const std::string& json, const std::string& field) {
  const auto parsed = ParseNoiseJson(json, Defaults());
  ASSERT_FALSE(parsed.ok()) << json;
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kInvalidArgument) << json;
  EXPECT_NE(std::string(parsed.status().message()).find(field), std::string::npos)
      << parsed.status();
}

TEST(ParseNoiseJson, AcceptsEveryName) {
  const auto parsed = ParseNoiseJson(
      R"({"ego": {"sigma_diag": 0.02, "sigma_cov": -1e-4},
          "non_ego": {"sigma_psi": 1e-3, "b0": 2e-3, "b1": 3e-4, "b2": 4e-5, "sigma_c": 0.05}})",
      Defaults());
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->ego.sigma_diag, 0.02);
  EXPECT_EQ(parsed->ego.sigma_cov, -1e-4);
  EXPECT_EQ(parsed->non_ego.sigma_psi, 1e-3);
  EXPECT_EQ(parsed->non_ego.b0, 2e-3);
  EXPECT_EQ(parsed->non_ego.b1, 3e-4);
  EXPECT_EQ(parsed->non_ego.b2, 4e-5);
  EXPECT_EQ(parsed->non_ego.sigma_c, 0.05);
}

TEST(ParseNoiseJson, MissingFieldsKeepTheDefaults) {
  const auto parsed = ParseNoiseJson(R"({"non_ego": {"b1": 0}})", Defaults());
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->non_ego.b1, 0.0);  // zero is allowed
  EXPECT_EQ(parsed->non_ego.b0, 0.5);
  EXPECT_EQ(parsed->ego.sigma_diag, 0.5);
  EXPECT_EQ(parsed->ego.sigma_cov, 0.1);
}

TEST(ParseNoiseJson, RejectsUnknownNamesNamingThem) {
  ExpectErrorNames(R"({"ego": {"sigma_dag": 0.1}})", "ego.sigma_dag");
  ExpectErrorNames(R"({"non_ego": {"sigma_r": 0.1}})", "non_ego.sigma_r");
  ExpectErrorNames(R"({"pedestrian": {}})", "pedestrian");
}

TEST(ParseNoiseJson, RejectsNegativeValuesNamingTheField) {
  for (const std::string name : {"sigma_psi", "b0", "b1", "b2", "sigma_c"}) {
    ExpectErrorNames(absl::StrCat(R"({"non_ego": {")", name, R"(": -0.01}})"),
                     absl::StrCat("non_ego.", name));
  }
  ExpectErrorNames(R"({"ego": {"sigma_diag": -0.1}})", "ego.sigma_diag");
  // sigma_cov may be negative, but |sigma_cov| <= sigma_diag^2: 0.1^2 = 0.01 < 0.02.
  ExpectErrorNames(R"({"ego": {"sigma_diag": 0.1, "sigma_cov": -0.02}})", "ego.sigma_cov");
}

TEST(ParseNoiseJson, RejectsNonNumbersNamingTheField) {
  ExpectErrorNames(R"({"ego": {"sigma_diag": "0.1"}})", "ego.sigma_diag");
  ExpectErrorNames(R"({"non_ego": {"b2": null}})", "non_ego.b2");
  ExpectErrorNames(R"({"non_ego": {"sigma_c": [0.1]}})", "non_ego.sigma_c");
  ExpectErrorNames(R"({"ego": 0.1})", "ego");
  EXPECT_FALSE(ParseNoiseJson("{not json", Defaults()).ok());
}

class ParseNoiseJsonFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = absl::StrCat(::testing::TempDir(), "/noise_json_", getpid(), "_",
                         ::testing::UnitTest::GetInstance()->current_test_info()->name(), ".json");
  }
  void TearDown() override { std::remove(path_.c_str()); }
  std::string path_;
};

TEST_F(ParseNoiseJsonFile, ReadsAFilePathAndReportsAMissingOne) {
  std::ofstream(path_) << R"({"non_ego": {"sigma_c": 0.07}})";
  const auto parsed = ParseNoiseJson(path_, Defaults());
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  EXPECT_EQ(parsed->non_ego.sigma_c, 0.07);
  std::remove(path_.c_str());
  EXPECT_EQ(ParseNoiseJson(path_, Defaults()).status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace trajbench::cli
