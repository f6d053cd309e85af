#include "clients/cli/eval_report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kOddScene[] = "s<&\"2";

eval::EvalResult HandBuiltResult() {
  eval::EvalResult result;
  result.predictor.name = "cv";
  result.predictor.version = "1.2";
  result.predictor.parameter_count = 42;
  result.predictor.marginal = true;
  result.predictor.joint = true;
  result.predictor.num_modes = 6;
  result.predictor.thread_safe = true;
  result.predictor.isolation = "process";
  result.data.protocol = "trajbench-homogenize-1";
  result.data.task = "marginal";
  result.data.source = scene::DatasetId::kWaymo;
  result.data.split = "val";
  result.data.num_history_steps = 11;
  result.data.horizon_steps = 80;
  result.data.num_scenes = 3;
  result.data.dropped = {{"no_target", 2}};
  result.data_path = "/data/wo_val.tbscache";
  result.task = homogenize::Task::kMarginal;
  result.horizon_steps = 60;
  result.policy = eval::FailurePolicy::kCountFailed;
  result.subset = eval::SubsetKind::kR20P;
  result.seed = 9;
  result.stationary_postprocess = true;
  result.realism_config = "2024";
  result.scenes = 3;
  result.failed_scenes = 1;
  result.failures = {
      {kOddScene, "worker killed by signal 11 (SIGSEGV)", absl::StatusCode::kAborted}};
  metrics::SceneMetrics row;
  row.scene_id = "s1";
  row.Set("minFDE6", 1.5);
  EXPECT_TRUE(result.per_scene.Add(row).ok());
  result.predict_ms = {{"s1", 12.5}, {kOddScene, 3.0}};
  result.metrics = {{"minFDE6", 1.5}, {"MR6", 0.25}, {"failed_fraction", 1.0 / 3.0}};
  result.ci95 = {{"minFDE6", {1.25, 1.75}}};
  result.predict_ms_p50 = 3.0;
  result.predict_ms_p95 = 12.5;
  result.wall_seconds = 2.0;
  return result;
}

TEST(EvalReportJsonTest, OneCacheDocument) {
  const eval::EvalResult result = HandBuiltResult();
  const nlohmann::ordered_json json =
      EvalReportToJson(result, PluginSource{"/lib/libcv.so", R"({"speed": 2})"});
  const nlohmann::ordered_json& plugin = json.at("plugin");
  EXPECT_EQ(plugin.at("name"), "cv");
  EXPECT_EQ(plugin.at("version"), "1.2");
  EXPECT_EQ(plugin.at("parameter_count"), 42);
  EXPECT_EQ(plugin.at("tasks"), nlohmann::ordered_json({"marginal", "joint"}));
  EXPECT_EQ(plugin.at("num_modes"), 6);
  EXPECT_EQ(plugin.at("thread_safe"), true);
  EXPECT_EQ(plugin.at("isolation"), "process");
  EXPECT_EQ(plugin.at("library"), "/lib/libcv.so");
  EXPECT_EQ(plugin.at("config").at("speed"), 2);
  const nlohmann::ordered_json& data = json.at("data");
  EXPECT_EQ(data.at("path"), "/data/wo_val.tbscache");
  EXPECT_EQ(data.at("protocol"), "trajbench-homogenize-1");
  EXPECT_EQ(data.at("task"), "marginal");
  EXPECT_EQ(data.at("source"), "wo");
  EXPECT_EQ(data.at("split"), "val");
  EXPECT_EQ(data.at("num_history_steps"), 11);
  EXPECT_EQ(data.at("horizon_steps"), 80);
  EXPECT_EQ(data.at("num_scenes"), 3);
  EXPECT_EQ(data.at("dropped").at("no_target"), 2);
  EXPECT_EQ(json.at("task"), "marginal");
  EXPECT_EQ(json.at("horizon_steps"), 60);
  EXPECT_EQ(json.at("subset"), "r20p");
  EXPECT_EQ(json.at("seed"), 9);
  EXPECT_EQ(json.at("failure_policy"), "count");
  EXPECT_EQ(json.at("postprocess"), true);
  EXPECT_EQ(json.at("scenes"), 3);
  EXPECT_EQ(json.at("failed_scenes"), 1);
  ASSERT_EQ(json.at("failures").size(), 1u);
  EXPECT_EQ(json.at("failures")[0].at("scene_id"), kOddScene);
  EXPECT_EQ(json.at("failures")[0].at("code"), "ABORTED");
  EXPECT_EQ(json.at("failures")[0].at("reason"), "worker killed by signal 11 (SIGSEGV)");
  EXPECT_TRUE(json.at("max_failures").is_null());  // unlimited
  EXPECT_TRUE(json.at("sandbox").is_null());       // no host limits given
  EXPECT_EQ(json.at("metrics").at("minFDE6"), 1.5);
  EXPECT_EQ(json.at("metrics").at("MR6"), 0.25);
  EXPECT_EQ(json.at("ci95").at("minFDE6"), nlohmann::ordered_json({1.25, 1.75}));
  EXPECT_EQ(json.at("timing").at("predict_ms_p50"), 3.0);
  EXPECT_EQ(json.at("timing").at("predict_ms_p95"), 12.5);
  EXPECT_EQ(json.at("timing").at("wall_seconds"), 2.0);
}

TEST(EvalReportJsonTest, MaxFailuresAndSandboxNextToThePolicy) {
  eval::EvalResult result = HandBuiltResult();
  result.max_failures = 4;
  const nlohmann::ordered_json json =
      EvalReportToJson(result, PluginSource{"x.so", "{}", SandboxLimits{"process", 2500, 1024, 3}});
  EXPECT_EQ(json.at("max_failures"), 4);
  const nlohmann::ordered_json& sandbox = json.at("sandbox");
  EXPECT_EQ(sandbox.at("isolation"), "process");
  EXPECT_EQ(sandbox.at("deadline_ms"), 2500);
  EXPECT_EQ(sandbox.at("memory_limit_mb"), 1024);
  EXPECT_EQ(sandbox.at("max_restarts"), 3);
  // Keys follow the documented order: failure_policy, max_failures, sandbox.
  std::vector<std::string> keys;
  for (const auto& item : json.items()) keys.push_back(item.key());
  const auto at = std::find(keys.begin(), keys.end(), "failure_policy");
  ASSERT_NE(at, keys.end());
  ASSERT_LT(at + 2, keys.end());
  EXPECT_EQ(*(at + 1), "max_failures");
  EXPECT_EQ(*(at + 2), "sandbox");
}

// The plugin's strings may hold any bytes: "\xff" is not UTF-8, "\x01" is a control character
// XML 1.0 cannot hold. The JSON still serialises (and parses) and the JUnit document is UTF-8
// with neither byte.
TEST(EvalReportTextTest, InvalidUtf8AndControlCharactersAreSafe) {
  eval::EvalResult result = HandBuiltResult();
  result.predictor.name = "cv\xff";
  result.failures = {{"s2", "bad \xff byte", absl::StatusCode::kInternal},
                     {"s3", "bell \x01 here", absl::StatusCode::kInternal}};
  const std::string json = DumpJson(EvalReportToJson(result, PluginSource{"x.so"}), 2);
  const nlohmann::json parsed = nlohmann::json::parse(json);
  EXPECT_EQ(parsed.at("plugin").at("name"), "cv\xEF\xBF\xBD");  // U+FFFD in UTF-8
  EXPECT_EQ(parsed.at("failures")[0].at("reason"), "bad \xEF\xBF\xBD byte");
  EXPECT_EQ(parsed.at("failures")[1].at("reason"), "bell \x01 here");  // JSON escapes it
  std::istringstream lines(PerSceneJsonLines({{"", &result}}));
  int count = 0;
  for (std::string line; std::getline(lines, line); ++count) {
    EXPECT_NO_THROW(nlohmann::json::parse(line)) << line;
  }
  EXPECT_EQ(count, 3);  // s1 scored, s2 and s3 failed
  const std::string xml = RenderJunit({}, {{"", &result}});
  EXPECT_THAT(xml, HasSubstr("bad \xEF\xBF\xBD byte"));
  EXPECT_THAT(xml, HasSubstr("bell  here"));  // the control character dropped
  EXPECT_EQ(xml.find('\xff'), std::string::npos);
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
  // The strict serialiser throws on invalid UTF-8: the document is valid UTF-8.
  EXPECT_NO_THROW(nlohmann::json(xml).dump());
}

// Truncated, overlong and surrogate sequences are replaced byte by byte; valid multi-byte text
// ("é" = C3 A9, "€" = E2 82 AC) is kept.
TEST(EvalReportTextTest, JunitKeepsValidUtf8AndReplacesMalformedSequences) {
  eval::EvalResult result = HandBuiltResult();
  result.failures = {
      {"s2", "\xC3\xA9 \xE2\x82\xAC \xC0\xAF \xED\xA0\x80 \xE2\x82", absl::StatusCode::kInternal}};
  const std::string xml = RenderJunit({}, {{"", &result}});
  const std::string fffd = "\xEF\xBF\xBD";
  // C0 AF: 2 bytes replaced; ED A0 80: 3 bytes; the truncated E2 82: 2 bytes.
  EXPECT_THAT(xml, HasSubstr(absl::StrCat("\xC3\xA9 \xE2\x82\xAC ", fffd, fffd, " ", fffd, fffd,
                                          fffd, " ", fffd, fffd, "\"")));
  EXPECT_NO_THROW(nlohmann::json(xml).dump());
}

TEST(JunitTest, RunErrorIsOneErroredTestcase) {
  const std::string xml = RenderJunitError("scene 'a<1': worker \xff killed");
  EXPECT_THAT(xml, HasSubstr("tests=\"1\" failures=\"0\" errors=\"1\""));
  EXPECT_THAT(
      xml, HasSubstr("<error message=\"scene &apos;a&lt;1&apos;: worker \xEF\xBF\xBD killed\">"));
  EXPECT_THAT(xml, HasSubstr("</error>\n  </testcase>"));
  EXPECT_NO_THROW(nlohmann::json(xml).dump());
}

TEST(EvalReportJsonTest, ConfigThatIsNotJsonStaysAString) {
  const nlohmann::ordered_json json =
      EvalReportToJson(HandBuiltResult(), PluginSource{"x.so", "speed=2"});
  EXPECT_EQ(json.at("plugin").at("config"), "speed=2");
}

eval::EvalComparison HandBuiltComparison() {
  eval::EvalComparison comparison;
  comparison.id = HandBuiltResult();
  comparison.ood = HandBuiltResult();
  comparison.ood.metrics["minFDE6"] = 3.0;
  // 1.5 -> 3.0: absolute 1.5, relative 100 * 1.5 / 1.5 = 100 %.
  comparison.delta["minFDE6"] = metrics::RobustnessDelta{1.5, 3.0, 1.5, 100.0};
  // id = 0: the relative change is undefined.
  comparison.delta["MR6"] = metrics::RobustnessDelta{0.0, 0.5, 0.5, std::nullopt};
  return comparison;
}

TEST(EvalReportJsonTest, TwoCacheDocument) {
  const nlohmann::ordered_json json =
      EvalComparisonToJson(HandBuiltComparison(), PluginSource{"x.so"});
  EXPECT_EQ(json.at("plugin").at("name"), "cv");
  EXPECT_EQ(json.at("task"), "marginal");
  EXPECT_EQ(json.at("horizon_steps"), 60);
  EXPECT_FALSE(json.at("id").contains("plugin"));
  EXPECT_EQ(json.at("id").at("metrics").at("minFDE6"), 1.5);
  EXPECT_EQ(json.at("ood").at("metrics").at("minFDE6"), 3.0);
  const nlohmann::ordered_json& delta = json.at("delta").at("minFDE6");
  EXPECT_EQ(delta.at("id"), 1.5);
  EXPECT_EQ(delta.at("ood"), 3.0);
  EXPECT_EQ(delta.at("absolute"), 1.5);
  EXPECT_EQ(delta.at("relative_percent"), 100.0);
  EXPECT_TRUE(json.at("delta").at("MR6").at("relative_percent").is_null());
}

TEST(EvalReportMarkdownTest, TablesHoldTheRows) {
  const std::string single = EvalReportToMarkdown(HandBuiltResult());
  EXPECT_THAT(single, HasSubstr("| metric | value | 95 % CI |"));
  EXPECT_THAT(single, HasSubstr("| minFDE6 | 1.5 | [1.25, 1.75] |"));
  EXPECT_THAT(single, HasSubstr("| MR6 | 0.25 |  |"));
  const std::string two = EvalComparisonToMarkdown(HandBuiltComparison());
  EXPECT_THAT(two, HasSubstr("| metric | ID | OoD | Δ | Δ% |"));
  EXPECT_THAT(two, HasSubstr("| minFDE6 | 1.5 | 3 | 1.5 | 100 |"));
  EXPECT_THAT(two, HasSubstr("| MR6 | 0 | 0.5 | 0.5 |  |"));
}

TEST(FailIfParseTest, EachOperatorAndPrefix) {
  struct Case {
    const char* text;
    FailIfScope scope;
    const char* metric;
    FailIfOperator op;
    double threshold;
  };
  const std::vector<Case> cases = {
      {"minFDE6>1.2", FailIfScope::kEvery, "minFDE6", FailIfOperator::kGreater, 1.2},
      {"id.minADE6>=0.5", FailIfScope::kId, "minADE6", FailIfOperator::kGreaterOrEqual, 0.5},
      {"ood.MR6<0.1", FailIfScope::kOod, "MR6", FailIfOperator::kLess, 0.1},
      {"delta.a2.minFDE6<=-3", FailIfScope::kDelta, "a2.minFDE6", FailIfOperator::kLessOrEqual,
       -3.0},
      {" metametric < 0.5 ", FailIfScope::kEvery, "metametric", FailIfOperator::kLess, 0.5},
  };
  for (const Case& c : cases) {
    absl::StatusOr<FailIf> check = ParseFailIf(c.text);
    ASSERT_TRUE(check.ok()) << c.text << ": " << check.status();
    EXPECT_EQ(check->scope, c.scope) << c.text;
    EXPECT_EQ(check->metric, c.metric) << c.text;
    EXPECT_EQ(check->op, c.op) << c.text;
    EXPECT_DOUBLE_EQ(check->threshold, c.threshold) << c.text;
  }
}

TEST(FailIfParseTest, BadExpressionsAreInvalid) {
  for (const char* text : {"minFDE6", "minFDE6=1", ">1.2", "id.>1", "minFDE6>", "minFDE6>abc",
                           "minFDE6>1.2x", "minFDE6>>1", "minFDE6>nan", "min FDE6>1"}) {
    const absl::Status status = ParseFailIf(text).status();
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << text;
    EXPECT_THAT(std::string(status.message()), HasSubstr(text)) << text;
  }
}

std::vector<FailIf> Checks(const std::vector<std::string>& texts) {
  std::vector<FailIf> checks;
  for (const std::string& text : texts) checks.push_back(*ParseFailIf(text));
  return checks;
}

TEST(FailIfCheckTest, CrossedNotCrossedAndAbsent) {
  // minFDE6 = 1.5: 1.5 > 1.2 crosses, 1.5 >= 1.5 crosses, 1.5 < 1.5 does not; MR6 = 0.25 <= 0.3
  // crosses; a metric never computed fails.
  const std::vector<FailIfOutcome> outcomes = CheckFailIf(
      Checks({"minFDE6>1.2", "minFDE6>=1.5", "minFDE6<1.5", "MR6<=0.3", "brier>1", "id.MR6>0.5"}),
      HandBuiltResult());
  ASSERT_EQ(outcomes.size(), 6u);
  EXPECT_TRUE(outcomes[0].crossed);
  EXPECT_TRUE(outcomes[1].crossed);
  EXPECT_FALSE(outcomes[2].crossed);
  EXPECT_TRUE(outcomes[3].crossed);
  EXPECT_TRUE(outcomes[4].crossed);
  EXPECT_EQ(outcomes[4].message, "metric brier not computed");
  EXPECT_FALSE(outcomes[5].crossed);
}

TEST(FailIfCheckTest, ComparisonScopes) {
  // ID minFDE6 1.5, OoD 3.0, delta 1.5.
  const std::vector<FailIfOutcome> outcomes = CheckFailIf(
      Checks({"minFDE6>2", "ood.minFDE6>2", "id.minFDE6>2", "delta.minFDE6>1", "delta.x>1"}),
      HandBuiltComparison());
  ASSERT_EQ(outcomes.size(), 6u);  // the unprefixed check runs on both results
  EXPECT_EQ(outcomes[0].name, "id: minFDE6>2");
  EXPECT_FALSE(outcomes[0].crossed);
  EXPECT_EQ(outcomes[1].name, "ood: minFDE6>2");
  EXPECT_TRUE(outcomes[1].crossed);
  EXPECT_TRUE(outcomes[2].crossed);   // ood 3 > 2
  EXPECT_FALSE(outcomes[3].crossed);  // id 1.5 > 2 is false
  EXPECT_TRUE(outcomes[4].crossed);   // delta 1.5 > 1
  EXPECT_TRUE(outcomes[5].crossed);
  EXPECT_EQ(outcomes[5].message, "metric x not computed");
}

TEST(JunitTest, WellFormedAndEscaped) {
  const eval::EvalResult result = HandBuiltResult();
  const std::vector<FailIfOutcome> outcomes =
      CheckFailIf(Checks({"minFDE6>1.2", "MR6<0.1"}), result);
  const std::string xml = RenderJunit(outcomes, {{"", &result}});
  EXPECT_THAT(xml, HasSubstr("<testsuite name=\"trajbench eval\" tests=\"3\" failures=\"2\""));
  EXPECT_THAT(xml, HasSubstr("name=\"minFDE6&gt;1.2\""));
  EXPECT_THAT(xml, HasSubstr("name=\"MR6&lt;0.1\"/>"));
  EXPECT_THAT(xml, HasSubstr("name=\"s&lt;&amp;&quot;2\""));
  EXPECT_THAT(xml, Not(HasSubstr(kOddScene)));
  // Every opened testcase is closed (self-closing or by </testcase>).
  size_t opened = 0, closed = 0;
  for (size_t at = xml.find("<testcase"); at != std::string::npos;
       at = xml.find("<testcase", at + 1)) {
    ++opened;
    const size_t end = xml.find('>', at);
    if (xml[end - 1] == '/') ++closed;
  }
  for (size_t at = xml.find("</testcase>"); at != std::string::npos;
       at = xml.find("</testcase>", at + 1)) {
    ++closed;
  }
  EXPECT_EQ(opened, 3u);
  EXPECT_EQ(closed, opened);
  // Every '&' starts one of the five XML entities.
  for (size_t at = xml.find('&'); at != std::string::npos; at = xml.find('&', at + 1)) {
    const std::string rest = xml.substr(at, 6);
    EXPECT_TRUE(rest.rfind("&lt;", 0) == 0 || rest.rfind("&gt;", 0) == 0 ||
                rest.rfind("&amp;", 0) == 0 || rest.rfind("&quot;", 0) == 0 ||
                rest.rfind("&apos;", 0) == 0)
        << rest;
  }
}

// A per-scene mean (weight 1) and a pooled rate (1 miss of 4 actors) keep their sum and weight.
TEST(PerSceneTest, OneLinePerPredictedScene) {
  eval::EvalResult result = HandBuiltResult();
  result.per_scene = metrics::MetricAccumulator();
  metrics::SceneMetrics row;
  row.scene_id = "s1";
  row.Set("minFDE6", 1.5);
  row.SetRatio("actorMR6", 1.0, 4.0);
  ASSERT_TRUE(result.per_scene.Add(row).ok());
  std::istringstream lines(PerSceneJsonLines({{"", &result}}));
  std::vector<nlohmann::ordered_json> rows;
  for (std::string line; std::getline(lines, line);)
    rows.push_back(nlohmann::ordered_json::parse(line));
  ASSERT_EQ(rows.size(), 2u);  // scene-id order: "s1" < "s<&\"2" ('1' < '<')
  EXPECT_EQ(rows[0].at("scene_id"), "s1");
  EXPECT_EQ(rows[0].at("metrics").at("minFDE6"),
            nlohmann::ordered_json({{"value", 1.5}, {"sum", 1.5}, {"weight", 1.0}}));
  EXPECT_EQ(rows[0].at("metrics").at("actorMR6"),
            nlohmann::ordered_json({{"value", 0.25}, {"sum", 1.0}, {"weight", 4.0}}));
  EXPECT_EQ(rows[0].at("predict_ms"), 12.5);
  EXPECT_EQ(rows[0].at("failed"), false);
  EXPECT_TRUE(rows[0].at("code").is_null());
  EXPECT_TRUE(rows[0].at("reason").is_null());
  EXPECT_EQ(rows[1].at("scene_id"), kOddScene);
  EXPECT_EQ(rows[1].at("failed"), true);
  EXPECT_EQ(rows[1].at("code"), "ABORTED");
  EXPECT_EQ(rows[1].at("reason"), "worker killed by signal 11 (SIGSEGV)");
  EXPECT_TRUE(rows[1].at("metrics").empty());
}

TEST(WriteFileAtomicallyTest, WritesAndLeavesNoTemporary) {
  const std::string path =
      absl::StrCat(::testing::TempDir(), "/eval_report_atomic_", ::getpid(), ".json");
  ASSERT_TRUE(WriteFileAtomically(path, "{}\n").ok());
  std::ifstream in(path);
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(contents, "{}\n");
  EXPECT_FALSE(std::ifstream(path + ".tmp").good());
  std::remove(path.c_str());
  EXPECT_EQ(WriteFileAtomically("/nonexistent-dir/x.json", "").code(),
            absl::StatusCode::kUnavailable);
}

}  // namespace
}  // namespace trajbench::cli
