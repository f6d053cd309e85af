#include "clients/cli/eval_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/unit/eval/eval_fixtures.h"

namespace trajbench::cli {
namespace {

using eval::testing::ShiftingPredictor;
using eval::testing::StraightScene;
using eval::testing::WriteCache;
using ::testing::HasSubstr;

std::string TempPath(const std::string& name) { return eval::testing::UniqueTempPath(name); }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<scene::Scene> Scenes(const std::string& prefix) {
  return {StraightScene(prefix + "0", 0.0), StraightScene(prefix + "1", 10.0),
          StraightScene(prefix + "2", 20.0)};
}

// The ID scenes are predicted 3 m to the side (minFDE6 = 3, MR6 = 1); the OoD scenes 1 m
// (minFDE6 = 1, MR6 = 0).
class EvalCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    id_scenes_ = Scenes("a2-");
    ood_scenes_ = Scenes("wo-");
    id_path_ = WriteCache(TempPath("a2_val.tbscache"), homogenize::Task::kMarginal, id_scenes_);
    ood_path_ = WriteCache(TempPath("wo_val.tbscache"), homogenize::Task::kMarginal, ood_scenes_);
    std::vector<scene::Scene> all = id_scenes_;
    all.insert(all.end(), ood_scenes_.begin(), ood_scenes_.end());
    predictor_ = std::make_unique<ShiftingPredictor>(
        all, [](const std::string& id, int) { return id.rfind("wo-", 0) == 0 ? 1.0 : 3.0; },
        std::map<std::string, absl::Status>{});
    request_.plugin = "libshifting.so";
    request_.data = {id_path_};
  }
  void TearDown() override {
    std::remove(id_path_.c_str());
    std::remove(ood_path_.c_str());
  }

  int Run(const EvalRequest& request, predictor::Predictor& predictor) {
    out_.str("");
    err_.str("");
    absl::StatusOr<EvalPlan> plan = PlanEval(request);
    EXPECT_TRUE(plan.ok()) << plan.status();
    if (!plan.ok()) return kEvalExitUsage;
    return RunEvalWithPredictor(request, *plan, predictor, out_, err_);
  }

  std::vector<scene::Scene> id_scenes_, ood_scenes_;
  std::string id_path_, ood_path_;
  std::unique_ptr<ShiftingPredictor> predictor_;
  EvalRequest request_;
  std::ostringstream out_, err_;
};

TEST_F(EvalCommandTest, PrintsTheJsonReport) {
  ASSERT_EQ(Run(request_, *predictor_), kEvalExitOk) << err_.str();
  const nlohmann::json json = nlohmann::json::parse(out_.str());
  EXPECT_EQ(json.at("plugin").at("name"), "shifting");
  EXPECT_EQ(json.at("plugin").at("library"), "libshifting.so");
  EXPECT_EQ(json.at("data").at("path"), id_path_);
  EXPECT_EQ(json.at("scenes"), 3);
  EXPECT_EQ(json.at("postprocess"), true);
  EXPECT_NEAR(json.at("metrics").at("minFDE6").get<double>(), 3.0, 1e-12);
  EXPECT_NEAR(json.at("metrics").at("MR6").get<double>(), 1.0, 1e-12);
  // The request's host limits (EvalRequest defaults) and an unlimited max_failures.
  EXPECT_TRUE(json.at("max_failures").is_null());
  EXPECT_EQ(json.at("sandbox").at("isolation"), "process");
  EXPECT_EQ(json.at("sandbox").at("deadline_ms"), 10000);
  EXPECT_EQ(json.at("sandbox").at("memory_limit_mb"), 8192);
  EXPECT_EQ(json.at("sandbox").at("max_restarts"), 16);
}

TEST_F(EvalCommandTest, ReportRecordsMaxFailuresAndLimits) {
  request_.on_failure = "count";
  request_.max_failures = 2;
  request_.deadline_ms = 500;
  request_.memory_limit_mb = 256;
  request_.max_restarts = 1;
  request_.isolation = "inprocess";
  ASSERT_EQ(Run(request_, *predictor_), kEvalExitOk) << err_.str();
  const nlohmann::json json = nlohmann::json::parse(out_.str());
  EXPECT_EQ(json.at("max_failures"), 2);
  EXPECT_EQ(json.at("sandbox"), nlohmann::json({{"isolation", "inprocess"},
                                                {"deadline_ms", 500},
                                                {"memory_limit_mb", 256},
                                                {"max_restarts", 1}}));
}

TEST_F(EvalCommandTest, ThresholdCrossedExitsOneAfterTheReport) {
  request_.fail_if = {"minFDE6>2.5"};
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitThresholdCrossed);
  EXPECT_TRUE(nlohmann::json::parse(out_.str()).contains("metrics"));
  request_.fail_if = {"minFDE6>3.5", "MR6<=1"};  // 3 > 3.5 no; 1 <= 1 yes
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitThresholdCrossed);
  request_.fail_if = {"minFDE6>3.5", "MR6<1"};
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitOk);
  request_.fail_if = {"brierMinFDE66>1"};  // never computed
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitThresholdCrossed);
}

TEST_F(EvalCommandTest, UsageErrors) {
  EvalRequest bad = request_;
  bad.fail_if = {"minFDE6~2"};
  EXPECT_EQ(PlanEval(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = request_;
  bad.fail_if = {"delta.minFDE6>1"};  // one cache
  EXPECT_THAT(std::string(PlanEval(bad).status().message()), HasSubstr("need an OoD cache"));
  bad = request_;
  bad.format = "xml";
  EXPECT_EQ(PlanEval(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = request_;
  bad.on_failure = "ignore";
  EXPECT_EQ(PlanEval(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = request_;
  bad.threads = 0;
  EXPECT_EQ(PlanEval(bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad = request_;
  bad.data = {id_path_, ood_path_, id_path_};
  EXPECT_EQ(PlanEval(bad).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(EvalCommandTest, FailedEvaluationExitsThree) {
  ShiftingPredictor crashing(
      id_scenes_, [](const std::string&, int) { return 0.0; },
      {{"a2-1", absl::AbortedError("worker killed by signal 11 (SIGSEGV)")}});
  EXPECT_EQ(Run(request_, crashing), kEvalExitFailed);
  EXPECT_THAT(err_.str(), HasSubstr("scene 'a2-1': worker killed by signal 11 (SIGSEGV)"));
  EXPECT_TRUE(out_.str().empty());
  // Counted instead, the run succeeds with one failed scene.
  request_.on_failure = "count";
  EXPECT_EQ(Run(request_, crashing), kEvalExitOk) << err_.str();
  EXPECT_EQ(nlohmann::json::parse(out_.str()).at("failed_scenes"), 1);
}

// A failed run with --format junit still writes a report: one errored testcase with the error.
TEST_F(EvalCommandTest, FailedEvaluationWritesAJunitError) {
  ShiftingPredictor crashing(
      id_scenes_, [](const std::string&, int) { return 0.0; },
      {{"a2-1", absl::AbortedError("worker killed by signal 11 (SIGSEGV)")}});
  request_.format = "junit";
  EXPECT_EQ(Run(request_, crashing), kEvalExitFailed);
  EXPECT_THAT(err_.str(), HasSubstr("scene 'a2-1': worker killed"));
  EXPECT_THAT(out_.str(), HasSubstr("errors=\"1\""));
  EXPECT_THAT(out_.str(),
              HasSubstr("<error message=\"scene &apos;a2-1&apos;: worker killed by signal 11 "
                        "(SIGSEGV)\">"));
  request_.out = TempPath("eval_failed.xml");
  EXPECT_EQ(Run(request_, crashing), kEvalExitFailed);
  EXPECT_TRUE(out_.str().empty());
  EXPECT_THAT(ReadFile(request_.out), HasSubstr("errors=\"1\""));
  std::remove(request_.out.c_str());
}

// A failure reason that is not UTF-8 ("\xff") or holds a control character ("\x01") from the
// plugin: the JSON report and the per-scene lines parse, the JUnit report is valid UTF-8.
TEST_F(EvalCommandTest, PluginBytesDoNotBreakTheReports) {
  ShiftingPredictor odd(id_scenes_, [](const std::string&, int) { return 0.0; },
                        {{"a2-0", absl::InternalError("bad \xff byte")},
                         {"a2-1", absl::InternalError("bell \x01 here")}});
  request_.on_failure = "count";
  request_.per_scene = TempPath("eval_odd_scenes.jsonl");
  ASSERT_EQ(Run(request_, odd), kEvalExitOk) << err_.str();
  const nlohmann::json json = nlohmann::json::parse(out_.str());
  ASSERT_EQ(json.at("failures").size(), 2u);
  EXPECT_EQ(json.at("failures")[0].at("code"), "INTERNAL");
  EXPECT_EQ(json.at("failures")[0].at("reason"), "scene 'a2-0': bad \xEF\xBF\xBD byte");
  std::istringstream lines(ReadFile(request_.per_scene));
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    EXPECT_NO_THROW(nlohmann::json::parse(line)) << line;
  }
  EXPECT_EQ(count, 3);
  std::remove(request_.per_scene.c_str());
  request_.per_scene.clear();
  request_.format = "junit";
  ASSERT_EQ(Run(request_, odd), kEvalExitOk) << err_.str();
  EXPECT_EQ(out_.str().find('\xff'), std::string::npos);
  EXPECT_EQ(out_.str().find('\x01'), std::string::npos);
  EXPECT_NO_THROW(nlohmann::json(out_.str()).dump());
}

TEST_F(EvalCommandTest, WritesOutAndPerSceneFiles) {
  request_.out = TempPath("eval_report.json");
  request_.per_scene = TempPath("eval_scenes.jsonl");
  request_.no_postprocess = true;
  ASSERT_EQ(Run(request_, *predictor_), kEvalExitOk) << err_.str();
  EXPECT_TRUE(out_.str().empty());
  const nlohmann::json json = nlohmann::json::parse(ReadFile(request_.out));
  EXPECT_EQ(json.at("postprocess"), false);
  std::istringstream lines(ReadFile(request_.per_scene));
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    const nlohmann::json row = nlohmann::json::parse(line);
    EXPECT_EQ(row.at("scene_id"), absl::StrCat("a2-", count));
    EXPECT_NEAR(row.at("metrics").at("minFDE6").at("value").get<double>(), 3.0, 1e-12);
    EXPECT_EQ(row.at("metrics").at("minFDE6").at("weight"), 1.0);  // a per-scene mean
    EXPECT_EQ(row.at("failed"), false);
  }
  EXPECT_EQ(count, 3);
  std::remove(request_.out.c_str());
  std::remove(request_.per_scene.c_str());
}

// ID minFDE6 = 3, OoD 1: delta = 1 - 3 = -2, relative -200 / 3 %.
TEST_F(EvalCommandTest, TwoCachesGiveDeltas) {
  request_.data = {id_path_, ood_path_};
  request_.fail_if = {"delta.minFDE6<-1.5"};
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitThresholdCrossed);
  const nlohmann::json json = nlohmann::json::parse(out_.str());
  EXPECT_EQ(json.at("id").at("data").at("path"), id_path_);
  EXPECT_EQ(json.at("ood").at("data").at("path"), ood_path_);
  EXPECT_NEAR(json.at("delta").at("minFDE6").at("absolute").get<double>(), -2.0, 1e-12);
  EXPECT_NEAR(json.at("delta").at("minFDE6").at("relative_percent").get<double>(), -200.0 / 3.0,
              1e-9);
  request_.format = "markdown";
  request_.fail_if.clear();
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitOk);
  EXPECT_THAT(out_.str(), HasSubstr("| metric | ID | OoD | Δ | Δ% |"));
  EXPECT_THAT(out_.str(), HasSubstr("| minFDE6 | 3 | 1 | -2 | -66.6667 |"));
  request_.format = "junit";
  request_.fail_if = {"ood.minFDE6>0.5"};
  EXPECT_EQ(Run(request_, *predictor_), kEvalExitThresholdCrossed);
  EXPECT_THAT(out_.str(),
              HasSubstr("<testsuite name=\"trajbench eval\" tests=\"3\" failures=\"1\""));
}

}  // namespace
}  // namespace trajbench::cli
