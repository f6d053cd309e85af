#include "server/suites/suite_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "nlohmann/json.hpp"
#include "tests/unit/eval/eval_fixtures.h"

namespace trajbench::suites {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

// A directory with an ID and an OoD marginal cache and a joint cache, and a config beside them.
class SuiteConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = eval::testing::UniqueTempPath("config");
    std::filesystem::create_directories(dir_ + "/caches");
    const std::vector<scene::Scene> scenes = {eval::testing::StraightScene("s-0", 0.0)};
    eval::testing::WriteCache(dir_ + "/caches/id.cache", homogenize::Task::kMarginal, scenes);
    eval::testing::WriteCache(dir_ + "/caches/ood.cache", homogenize::Task::kMarginal, scenes);
    eval::testing::WriteCache(dir_ + "/caches/joint.cache", homogenize::Task::kJoint, scenes);
    std::filesystem::create_directories(dir_ + "/wo/val");
  }

  static json GoodSuite() {
    return json{{"name", "a2-to-wo-marginal"},
                {"description", "A2 to WO"},
                {"task", "marginal"},
                {"horizon_steps", 6},
                {"id", {{"name", "a2-val"}, {"cache", "caches/id.cache"}}},
                {"ood", {{"name", "wo-val"}, {"cache", "caches/ood.cache"}}},
                {"metric", "ood.minFDE6"},
                {"order", "asc"},
                {"metrics", {"minADE6", "minFDE6", "MR6"}}};
  }

  std::string Write(const json& document) {
    const std::string path = dir_ + "/server.json";
    std::ofstream(path) << document.dump(2);
    return path;
  }

  absl::Status LoadSuite(const json& suite) {
    return LoadServerConfig(Write(json{{"suites", {suite}}})).status();
  }

  std::string dir_;
};

TEST_F(SuiteConfigTest, GoodFileWithDefaults) {
  json document{{"suites", {GoodSuite()}},
                {"truth", {{{"name", "wo-val"}, {"dataset", "wo"}, {"paths", {"wo/val"}}}}}};
  absl::StatusOr<ServerConfig> config = LoadServerConfig(Write(document));
  ASSERT_TRUE(config.ok()) << config.status();
  ASSERT_EQ(config->suites.size(), 1u);
  const SuiteConfig& suite = config->suites[0];
  EXPECT_EQ(suite.name, "a2-to-wo-marginal");
  EXPECT_EQ(suite.description, "A2 to WO");
  EXPECT_EQ(suite.task, homogenize::Task::kMarginal);
  EXPECT_EQ(suite.horizon_steps, 6);
  EXPECT_EQ(suite.id.name, "a2-val");
  // Relative to the config file's directory.
  EXPECT_EQ(suite.id.cache_path,
            (std::filesystem::absolute(dir_) / "caches/id.cache").lexically_normal().string());
  EXPECT_EQ(suite.headline_scope, "ood");
  EXPECT_EQ(suite.headline_metric, "minFDE6");
  EXPECT_TRUE(suite.ascending);
  EXPECT_EQ(suite.metrics, (std::vector<std::string>{"minADE6", "minFDE6", "MR6"}));
  // The defaults of suite_config.h.
  EXPECT_EQ(suite.subsets, (std::vector<eval::SubsetKind>{eval::SubsetKind::kAll}));
  EXPECT_EQ(suite.num_modes, 6);
  EXPECT_EQ(suite.seed, 0u);
  EXPECT_EQ(suite.threads, 2);
  EXPECT_EQ(suite.deadline_ms, 2000);
  EXPECT_EQ(suite.memory_limit_mb, 4096);
  EXPECT_EQ(config->FindSuite("a2-to-wo-marginal"), &config->suites[0]);
  EXPECT_EQ(config->FindSuite("x"), nullptr);
  ASSERT_EQ(config->truth_sets.size(), 1u);
  EXPECT_EQ(config->truth_sets[0].dataset, "wo");
  EXPECT_EQ(config->truth_sets[0].paths[0],
            (std::filesystem::absolute(dir_) / "wo/val").lexically_normal().string());
  EXPECT_NE(config->FindTruth("wo-val"), nullptr);
}

TEST_F(SuiteConfigTest, SubsetPrefixedHeadlineAndOptionalFields) {
  json suite = GoodSuite();
  suite["subsets"] = {"all", "r20p"};
  suite["metric"] = "delta.r20p.minADE6";
  suite["order"] = "desc";
  suite["num_modes"] = 3;
  suite["seed"] = 7;
  suite["threads"] = 1;
  suite["deadline_ms"] = 50;
  suite["memory_limit_mb"] = 256;
  absl::StatusOr<ServerConfig> config = LoadServerConfig(Write(json{{"suites", {suite}}}));
  ASSERT_TRUE(config.ok()) << config.status();
  const SuiteConfig& parsed = config->suites[0];
  EXPECT_EQ(parsed.headline_scope, "delta");
  EXPECT_EQ(parsed.headline_metric, "r20p.minADE6");
  EXPECT_FALSE(parsed.ascending);
  EXPECT_EQ(parsed.subsets,
            (std::vector<eval::SubsetKind>{eval::SubsetKind::kAll, eval::SubsetKind::kR20P}));
  EXPECT_EQ(parsed.num_modes, 3);
  EXPECT_EQ(parsed.seed, 7u);
  EXPECT_EQ(parsed.threads, 1);
  EXPECT_EQ(parsed.deadline_ms, 50);
  EXPECT_EQ(parsed.memory_limit_mb, 256);

  // The JSON form loads back to the same suite.
  const std::string path = dir_ + "/again.json";
  std::ofstream(path) << "{\"suites\": [" << SuiteConfigToJson(parsed) << "]}";
  absl::StatusOr<ServerConfig> again = LoadServerConfig(path);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(SuiteConfigToJson(again->suites[0]), SuiteConfigToJson(parsed));
  EXPECT_EQ(again->suites[0].id.cache_path, parsed.id.cache_path);
}

TEST_F(SuiteConfigTest, SimAgentsDefaultsTo32Modes) {
  eval::testing::WriteCache(dir_ + "/caches/sim.cache", homogenize::Task::kSimAgents,
                            {eval::testing::StraightScene("s-0", 0.0)});
  json suite = GoodSuite();
  suite["task"] = "sim-agents";
  suite["id"]["cache"] = "caches/sim.cache";
  suite["ood"]["cache"] = "caches/sim.cache";
  absl::StatusOr<ServerConfig> config = LoadServerConfig(Write(json{{"suites", {suite}}}));
  ASSERT_TRUE(config.ok()) << config.status();
  EXPECT_EQ(config->suites[0].num_modes, 32);
}

TEST_F(SuiteConfigTest, TaskMismatchWithTheCachesIsNamed) {
  json suite = GoodSuite();
  suite["task"] = "sim-agents";
  // The caches hold marginal scenes: the task check names the cache field.
  const absl::Status status = LoadSuite(suite);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("'cache'"));
  EXPECT_THAT(status.message(), HasSubstr("marginal"));
}

TEST_F(SuiteConfigTest, EachBadFieldIsNamed) {
  struct Case {
    std::string field;
    json value;  // null: remove the field
  };
  const std::vector<Case> cases = {
      {"name", json()},
      {"name", ""},
      {"task", "forecast"},
      {"task", 3},
      {"horizon_steps", 0},
      {"horizon_steps", 7},  // longer than the caches' 6 steps: named as the cache field below
      {"horizon_steps", "6"},
      {"id", json()},
      {"ood", "wo-val"},
      {"metric", "minFDE6"},
      {"metric", "test.minFDE6"},
      {"metric", "ood.brierFDE"},
      {"metric", "ood.r20p.minFDE6"},  // r20p is not a subset of the suite
      {"order", "up"},
      {"metrics", json::array()},
      {"metrics", {"minADE6", 4}},
      {"subsets", {"all", "r50p"}},
      {"subsets", {"all", "all"}},
      {"num_modes", 0},
      {"seed", -1},
      {"threads", 0},
      {"deadline_ms", 0},
      {"memory_limit_mb", 0},
      {"colour", "red"},
  };
  for (const Case& c : cases) {
    json suite = GoodSuite();
    if (c.value.is_null()) {
      suite.erase(c.field);
    } else {
      suite[c.field] = c.value;
    }
    const absl::Status status = LoadSuite(suite);
    const std::string named =
        c.field == "horizon_steps" && c.value == 7 ? "'cache'" : "'" + c.field + "'";
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.field << " " << c.value;
    EXPECT_THAT(status.message(), HasSubstr(named)) << c.field << " " << c.value;
    if (c.field != "name") {
      EXPECT_THAT(status.message(), HasSubstr("a2-to-wo-marginal")) << c.field;
    }
  }
}

// A suite without "ood" is ID-only: it must rank by an ID value, and says it has no OoD split.
TEST_F(SuiteConfigTest, IdOnlySuiteRanksByIdAndOmitsTheOodSplit) {
  json suite = GoodSuite();
  suite.erase("ood");
  suite["name"] = "a2-marginal-6s";
  suite["metric"] = "id.minFDE6";
  absl::StatusOr<ServerConfig> config = LoadServerConfig(Write(json{{"suites", {suite}}}));
  ASSERT_TRUE(config.ok()) << config.status();
  const SuiteConfig& loaded = config->suites.at(0);
  EXPECT_FALSE(loaded.has_ood());
  EXPECT_TRUE(loaded.ood.name.empty());
  EXPECT_EQ(loaded.headline_scope, "id");
  EXPECT_FALSE(json::parse(SuiteConfigToJson(loaded)).contains("ood"));

  for (const char* headline : {"ood.minFDE6", "delta.minFDE6"}) {
    suite["metric"] = headline;
    const absl::Status status = LoadSuite(suite);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << headline;
    EXPECT_THAT(status.message(), HasSubstr("'metric'")) << headline;
    EXPECT_THAT(status.message(), HasSubstr("'ood'")) << headline;
  }
}

TEST_F(SuiteConfigTest, CachesMustExistAndMatchTheTask) {
  json suite = GoodSuite();
  suite["ood"]["cache"] = "caches/missing.cache";
  absl::Status status = LoadSuite(suite);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("split 'ood'"));
  EXPECT_THAT(status.message(), HasSubstr("does not exist"));

  suite = GoodSuite();
  suite["id"]["cache"] = "caches/joint.cache";
  status = LoadSuite(suite);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("split 'id'"));
  EXPECT_THAT(status.message(), HasSubstr("'joint'"));

  suite = GoodSuite();
  suite["id"]["cache"] = "server.json";  // not a cache
  status = LoadSuite(suite);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("cannot be read"));
}

TEST_F(SuiteConfigTest, TopLevelAndTruthErrors) {
  EXPECT_EQ(LoadServerConfig(dir_ + "/absent.json").status().code(), absl::StatusCode::kNotFound);
  const std::string path = dir_ + "/broken.json";
  std::ofstream(path) << "{\"suites\": [";
  EXPECT_EQ(LoadServerConfig(path).status().code(), absl::StatusCode::kInvalidArgument);

  absl::Status status = LoadServerConfig(Write(json{{"suite", json::array()}})).status();
  EXPECT_THAT(status.message(), HasSubstr("'suite'"));
  status = LoadServerConfig(Write(json{{"suites", {GoodSuite(), GoodSuite()}}})).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("repeats"));

  const json truth_cases[] = {
      {{"name", "t"}, {"dataset", "nuscenes"}, {"paths", {"wo/val"}}},
      {{"name", "t"}, {"dataset", "wo"}, {"paths", {"wo/absent"}}},
      {{"name", "t"}, {"dataset", "wo"}},
  };
  const char* fields[] = {"'dataset'", "'paths'", "'paths'"};
  for (size_t i = 0; i < 3; ++i) {
    status = LoadServerConfig(Write(json{{"suites", {GoodSuite()}}, {"truth", {truth_cases[i]}}}))
                 .status();
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << i;
    EXPECT_THAT(status.message(), HasSubstr(fields[i])) << i;
    EXPECT_THAT(status.message(), HasSubstr("truth set 't'")) << i;
  }
}

}  // namespace
}  // namespace trajbench::suites
