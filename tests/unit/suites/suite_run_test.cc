#include "server/suites/suite_run.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "nlohmann/json.hpp"
#include "server/eval/evaluator.h"
#include "tests/unit/eval/eval_fixtures.h"

namespace trajbench::suites {
namespace {

using ::testing::HasSubstr;

constexpr int kScenes = 10;

std::vector<scene::Scene> Scenes(const std::string& prefix) {
  std::vector<scene::Scene> scenes;
  for (int i = 0; i < kScenes; ++i) {
    scenes.push_back(eval::testing::StraightScene(absl::StrCat(prefix, "-", i), 10.0 * i));
  }
  return scenes;
}

// ID scenes "id-*", OoD scenes "ood-*" (straight lines at 10 m/s, eval_fixtures.h). The predictor
// returns the truth shifted sideways by 1 m on ID scenes and by 3 m on OoD scenes, in every
// mode and at every step: every displacement error is the shift, so minADE6 = minFDE6 = 1 (ID)
// and 3 (OoD); with the 2 m miss threshold MR6 = 0 (ID) and 1 (OoD).
class RunSuiteTest : public ::testing::Test {
 protected:
  void SetUp() override {
    id_scenes_ = Scenes("id");
    ood_scenes_ = Scenes("ood");
    suite_.name = "test-suite";
    suite_.task = homogenize::Task::kMarginal;
    suite_.horizon_steps = eval::testing::kFuture;
    suite_.id = {"a2-val", eval::testing::WriteCache(eval::testing::UniqueTempPath("id.cache"),
                                                     homogenize::Task::kMarginal, id_scenes_)};
    suite_.ood = {"wo-val", eval::testing::WriteCache(eval::testing::UniqueTempPath("ood.cache"),
                                                      homogenize::Task::kMarginal, ood_scenes_)};
    suite_.headline_metric = "minFDE6";
    suite_.metrics = {"minADE6", "minFDE6", "MR6"};
    suite_.threads = 2;
  }

  eval::testing::ShiftingPredictor Predictor(std::map<std::string, absl::Status> failures = {}) {
    std::vector<scene::Scene> all = id_scenes_;
    all.insert(all.end(), ood_scenes_.begin(), ood_scenes_.end());
    return eval::testing::ShiftingPredictor(
        all,
        [](const std::string& scene_id, int) {
          return absl::StartsWith(scene_id, "ood") ? 3.0 : 1.0;
        },
        std::move(failures));
  }

  std::vector<scene::Scene> id_scenes_;
  std::vector<scene::Scene> ood_scenes_;
  SuiteConfig suite_;
};

const store::MetricRow* Find(const store::SubmissionResults& results, const std::string& scope,
                             const std::string& metric) {
  for (const store::MetricRow& row : results.metrics) {
    if (row.scope == scope && row.metric == metric) return &row;
  }
  return nullptr;
}

TEST_F(RunSuiteTest, ValuesIdOodAndDeltasByHand) {
  eval::testing::ShiftingPredictor predictor = Predictor();
  absl::StatusOr<store::SubmissionResults> results = RunSuite(suite_, predictor, {});
  ASSERT_TRUE(results.ok()) << results.status();
  const std::map<std::pair<std::string, std::string>, double> expected = {
      {{"id", "minADE6"}, 1.0},
      {{"id", "minFDE6"}, 1.0},
      {{"id", "MR6"}, 0.0},
      {{"ood", "minADE6"}, 3.0},
      {{"ood", "minFDE6"}, 3.0},
      {{"ood", "MR6"}, 1.0},
      {{"delta", "minADE6"}, 2.0},
      {{"delta", "minFDE6"}, 2.0},
      {{"delta", "MR6"}, 1.0},
      // 100 (3 - 1) / 1; MR6 has no percent change (its ID value is 0).
      {{"delta_percent", "minADE6"}, 200.0},
      {{"delta_percent", "minFDE6"}, 200.0},
  };
  for (const auto& [key, value] : expected) {
    const store::MetricRow* row = Find(*results, key.first, key.second);
    ASSERT_NE(row, nullptr) << key.first << "." << key.second;
    EXPECT_NEAR(row->value, value, 1e-9) << key.first << "." << key.second;
  }
  EXPECT_EQ(Find(*results, "delta_percent", "MR6"), nullptr);
  EXPECT_EQ(Find(*results, "id", "failed_fraction")->value, 0.0);
  // Bootstrap intervals for per-scene values; every scene has the same error, so the interval
  // collapses onto the value.
  const store::MetricRow* ood_ade = Find(*results, "ood", "minADE6");
  ASSERT_TRUE(ood_ade->ci_low.has_value() && ood_ade->ci_high.has_value());
  EXPECT_NEAR(*ood_ade->ci_low, 3.0, 1e-9);
  EXPECT_NEAR(*ood_ade->ci_high, 3.0, 1e-9);

  ASSERT_EQ(results->splits.size(), 2u);
  EXPECT_EQ(results->splits[0].scope, "id");
  EXPECT_EQ(results->splits[0].subset, "all");
  EXPECT_EQ(results->splits[0].dataset, "a2-val");
  EXPECT_EQ(results->splits[0].scenes, kScenes);
  EXPECT_EQ(results->splits[1].scope, "ood");
  EXPECT_EQ(results->splits[1].dataset, "wo-val");

  // Per-scene rows of the ID split only.
  ASSERT_EQ(results->scenes.size(), static_cast<size_t>(kScenes));
  EXPECT_EQ(results->scenes[0].scene_id, "id-0");
  const nlohmann::json values = nlohmann::json::parse(results->scenes[0].metrics_json);
  EXPECT_NEAR(values.at("minADE6").get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(values.at("MR6").get<double>(), 0.0, 1e-9);
  EXPECT_LE(results->predict_ms_p50, results->predict_ms_p95);
}

// Without an OoD split only the ID runs happen: the ID values of the test above (1 m shift), no
// OoD, delta or delta_percent rows, one split, and the ID per-scene rows.
TEST_F(RunSuiteTest, IdOnlySuiteHasIdRowsAndNoDeltas) {
  suite_.ood = {};
  suite_.headline_scope = "id";
  eval::testing::ShiftingPredictor predictor = Predictor();
  absl::StatusOr<store::SubmissionResults> results = RunSuite(suite_, predictor, {});
  ASSERT_TRUE(results.ok()) << results.status();
  EXPECT_NEAR(Find(*results, "id", "minADE6")->value, 1.0, 1e-9);
  EXPECT_NEAR(Find(*results, "id", "minFDE6")->value, 1.0, 1e-9);
  EXPECT_NEAR(Find(*results, "id", "MR6")->value, 0.0, 1e-9);
  for (const store::MetricRow& row : results->metrics) EXPECT_EQ(row.scope, "id") << row.metric;
  ASSERT_EQ(results->splits.size(), 1u);
  EXPECT_EQ(results->splits[0].scope, "id");
  EXPECT_EQ(results->scenes.size(), static_cast<size_t>(kScenes));
  EXPECT_EQ(results->splits[0].scenes, kScenes);
}

TEST_F(RunSuiteTest, RowsEqualEvaluateAndDeltaIsTheDifference) {
  eval::testing::ShiftingPredictor predictor = Predictor();
  absl::StatusOr<store::SubmissionResults> results = RunSuite(suite_, predictor, {});
  ASSERT_TRUE(results.ok()) << results.status();
  eval::EvalOptions options;
  options.policy = eval::FailurePolicy::kCountFailed;
  absl::StatusOr<eval::EvalResult> id = eval::Evaluate(suite_.id.cache_path, predictor, options);
  absl::StatusOr<eval::EvalResult> ood = eval::Evaluate(suite_.ood.cache_path, predictor, options);
  ASSERT_TRUE(id.ok() && ood.ok());
  for (const auto& [scope, run] :
       {std::pair<std::string, const eval::EvalResult*>{"id", &*id}, {"ood", &*ood}}) {
    for (const auto& [metric, value] : run->metrics) {
      const store::MetricRow* row = Find(*results, scope, metric);
      ASSERT_NE(row, nullptr) << scope << "." << metric;
      EXPECT_EQ(row->value, value) << scope << "." << metric;
      if (const auto ci = run->ci95.find(metric); ci != run->ci95.end()) {
        EXPECT_EQ(row->ci_low, ci->second.first);
        EXPECT_EQ(row->ci_high, ci->second.second);
      }
    }
  }
  for (const store::MetricRow& row : results->metrics) {
    if (row.scope != "delta") continue;
    EXPECT_EQ(row.value,
              Find(*results, "ood", row.metric)->value - Find(*results, "id", row.metric)->value)
        << row.metric;
  }
}

TEST_F(RunSuiteTest, SubsetsArePrefixed) {
  suite_.subsets = {eval::SubsetKind::kAll, eval::SubsetKind::kR20P};
  eval::testing::ShiftingPredictor predictor = Predictor();
  absl::StatusOr<store::SubmissionResults> results = RunSuite(suite_, predictor, {});
  ASSERT_TRUE(results.ok()) << results.status();
  ASSERT_EQ(results->splits.size(), 4u);
  // R20P of 10 scenes: round(10 / 5) = 2.
  int r20p_splits = 0;
  for (const store::SplitSummary& split : results->splits) {
    if (split.subset != "r20p") continue;
    ++r20p_splits;
    EXPECT_EQ(split.scenes, 2);
  }
  EXPECT_EQ(r20p_splits, 2);
  EXPECT_NEAR(Find(*results, "id", "r20p.minADE6")->value, 1.0, 1e-9);
  EXPECT_NEAR(Find(*results, "ood", "r20p.minADE6")->value, 3.0, 1e-9);
  EXPECT_NEAR(Find(*results, "delta", "r20p.minADE6")->value, 2.0, 1e-9);
  EXPECT_NEAR(Find(*results, "delta", "minADE6")->value, 2.0, 1e-9);
  // Scene rows come from the ID split's subset all only.
  EXPECT_EQ(results->scenes.size(), static_cast<size_t>(kScenes));
}

TEST_F(RunSuiteTest, FailedScenesAreCountedAndListed) {
  eval::testing::ShiftingPredictor predictor =
      Predictor({{"id-3", absl::InternalError("model blew up")},
                 {"ood-5", absl::InvalidArgumentError("NaN in mode 2")}});
  absl::StatusOr<store::SubmissionResults> results = RunSuite(suite_, predictor, {});
  ASSERT_TRUE(results.ok()) << results.status();
  EXPECT_EQ(results->splits[0].failed_scenes, 1);
  EXPECT_EQ(results->splits[1].failed_scenes, 1);
  // 1 of 10 scenes failed in each split.
  EXPECT_NEAR(Find(*results, "id", "failed_fraction")->value, 0.1, 1e-12);
  EXPECT_NEAR(Find(*results, "delta", "failed_fraction")->value, 0.0, 1e-12);
  // The other scenes still score 1 m.
  EXPECT_NEAR(Find(*results, "id", "minADE6")->value, 1.0, 1e-9);
  ASSERT_EQ(results->scenes.size(), static_cast<size_t>(kScenes));
  const store::SceneRow& failed = results->scenes[3];
  EXPECT_EQ(failed.scene_id, "id-3");
  EXPECT_TRUE(failed.failed);
  EXPECT_THAT(failed.failure_reason, HasSubstr("model blew up"));
  EXPECT_FALSE(results->scenes[4].failed);
}

TEST_F(RunSuiteTest, ProgressCountsEverySplitAgainstAKnownTotal) {
  suite_.subsets = {eval::SubsetKind::kAll, eval::SubsetKind::kR20P};
  struct Call {
    std::string split;
    int64_t done, failed, total;
  };
  std::mutex mutex;
  std::vector<Call> calls;
  SuiteRunOptions options;
  options.threads = 1;
  options.progress = [&](const std::string& split, int64_t done, int64_t failed, int64_t total) {
    std::lock_guard<std::mutex> lock(mutex);
    calls.push_back(Call{split, done, failed, total});
  };
  eval::testing::ShiftingPredictor predictor = Predictor();
  ASSERT_TRUE(RunSuite(suite_, predictor, options).ok());
  ASSERT_FALSE(calls.empty());
  // 10 + 2 ID scenes, 10 + 2 OoD scenes, known from the first call.
  constexpr int64_t kTotal = 24;
  int64_t last_done = 0;
  std::vector<std::string> splits;
  for (const Call& call : calls) {
    EXPECT_EQ(call.total, kTotal);
    EXPECT_GE(call.done, last_done);
    last_done = call.done;
    if (splits.empty() || splits.back() != call.split) splits.push_back(call.split);
  }
  EXPECT_EQ(calls.back().done, kTotal);
  EXPECT_EQ(calls.back().failed, 0);
  EXPECT_EQ(splits, (std::vector<std::string>{"id", "id.r20p", "ood", "ood.r20p"}));
}

TEST_F(RunSuiteTest, AnUnreadableCacheIsAnError) {
  suite_.ood.cache_path = eval::testing::UniqueTempPath("absent.cache");
  eval::testing::ShiftingPredictor predictor = Predictor();
  const absl::Status status = RunSuite(suite_, predictor, {}).status();
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(status.message(), HasSubstr("test-suite"));
}

}  // namespace
}  // namespace trajbench::suites
