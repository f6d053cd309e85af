#include "clients/cli/submission_render.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace trajbench::cli {
namespace {

v1::MetricValue Value(const std::string& name, double value) {
  v1::MetricValue metric;
  metric.set_name(name);
  metric.set_value(value);
  return metric;
}

// A finished submission: ID minFDE6 2.0 [1.5, 2.5] on 10 scenes, OoD minFDE6 3.0 on 8 scenes,
// so Delta = 3.0 - 2.0 = 1.0 and Delta % = 100 * 1.0 / 2.0 = 50; one per-scene row.
v1::Submission FinishedSubmission() {
  v1::Submission submission;
  submission.set_id(5);
  submission.set_suite("a2-to-wo-marginal");
  submission.set_user("alice");
  submission.set_kind(v1::SUBMISSION_KIND_PLUGIN);
  submission.set_status(v1::SUBMISSION_STATUS_FINISHED);
  submission.set_name("constant_velocity");
  submission.set_version("1.0");
  submission.set_trained_on("nothing");
  submission.set_plugin_sha256("ab12");
  submission.set_created_unix_ms(1000);
  submission.set_finished_unix_ms(61000);
  v1::SplitResult* id = submission.add_results();
  id->set_split("id");
  id->set_dataset("a2-val");
  id->set_scenes(10);
  id->set_predict_ms_p50(0.5);
  *id->add_metrics() = Value("minFDE6", 2.0);
  id->mutable_metrics(0)->set_has_interval(true);
  id->mutable_metrics(0)->set_ci_low(1.5);
  id->mutable_metrics(0)->set_ci_high(2.5);
  v1::SplitResult* ood = submission.add_results();
  ood->set_split("ood");
  ood->set_dataset("wo-val");
  ood->set_scenes(8);
  ood->set_failed_scenes(1);
  *ood->add_metrics() = Value("minFDE6", 3.0);
  v1::MetricDelta* delta = submission.add_deltas();
  delta->set_name("minFDE6");
  delta->set_id(2.0);
  delta->set_ood(3.0);
  delta->set_delta(1.0);
  delta->set_delta_percent(50.0);
  v1::SceneResult* scene = submission.add_scenes();
  scene->set_scene_id("scene-a");
  scene->set_predict_ms(0.75);
  *scene->add_metrics() = Value("minFDE6", 1.25);
  return submission;
}

TEST(SubmissionStatusNameTest, EveryStatus) {
  EXPECT_EQ(SubmissionStatusName(v1::SUBMISSION_STATUS_QUEUED), "queued");
  EXPECT_EQ(SubmissionStatusName(v1::SUBMISSION_STATUS_RUNNING), "running");
  EXPECT_EQ(SubmissionStatusName(v1::SUBMISSION_STATUS_FINISHED), "finished");
  EXPECT_EQ(SubmissionStatusName(v1::SUBMISSION_STATUS_FAILED), "failed");
  EXPECT_EQ(SubmissionStatusName(v1::SUBMISSION_STATUS_UNSPECIFIED), "unspecified");
}

TEST(SubmissionToJsonTest, SplitsKeyedByNameWithIntervalsDeltasAndScenes) {
  const nlohmann::ordered_json json = SubmissionToJson(FinishedSubmission());
  EXPECT_EQ(json["id"], 5);
  EXPECT_EQ(json["status"], "finished");
  EXPECT_EQ(json["kind"], "plugin");
  EXPECT_EQ(json["name"], "constant_velocity");
  EXPECT_EQ(json["plugin_sha256"], "ab12");
  EXPECT_EQ(json["finished_unix_ms"], 61000);
  EXPECT_EQ(json["results"]["id"]["dataset"], "a2-val");
  EXPECT_EQ(json["results"]["id"]["scenes"], 10);
  EXPECT_DOUBLE_EQ(json["results"]["id"]["metrics"]["minFDE6"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(json["results"]["id"]["ci95"]["minFDE6"][0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(json["results"]["id"]["ci95"]["minFDE6"][1].get<double>(), 2.5);
  EXPECT_EQ(json["results"]["ood"]["failed_scenes"], 1);
  EXPECT_FALSE(json["results"]["ood"]["ci95"].contains("minFDE6"));  // no interval sent
  EXPECT_DOUBLE_EQ(json["deltas"]["minFDE6"]["delta"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(json["deltas"]["minFDE6"]["delta_percent"].get<double>(), 50.0);
  ASSERT_EQ(json["scenes"].size(), 1u);
  EXPECT_EQ(json["scenes"][0]["scene_id"], "scene-a");
  EXPECT_DOUBLE_EQ(json["scenes"][0]["metrics"]["minFDE6"].get<double>(), 1.25);
}

TEST(SubmissionToJsonTest, NonFiniteDeltaPercentIsNull) {
  v1::Submission submission;
  v1::MetricDelta* delta = submission.add_deltas();
  delta->set_name("MR6");
  delta->set_delta_percent(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(SubmissionToJson(submission)["deltas"]["MR6"]["delta_percent"].is_null());
}

TEST(SubmissionToTextTest, HeaderSplitsDeltasAndScenes) {
  const std::string text = SubmissionToText(FinishedSubmission());
  EXPECT_EQ(text.rfind("submission 5  finished\n", 0), 0u) << text;
  EXPECT_NE(text.find("model        constant_velocity 1.0 (plugin, 0 parameters)\n"),
            std::string::npos)
      << text;
  // 1,000 ms and 61,000 ms after the epoch.
  EXPECT_NE(text.find("created      1970-01-01T00:00:01Z\n"), std::string::npos) << text;
  EXPECT_NE(text.find("finished     1970-01-01T00:01:01Z\n"), std::string::npos) << text;
  EXPECT_NE(text.find("split id (a2-val): 10 scenes, 0 failed, predict ms p50 0.500"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("minFDE6  2.0000  [1.5000, 2.5000]"), std::string::npos) << text;
  EXPECT_NE(text.find("split ood (wo-val): 8 scenes, 1 failed"), std::string::npos) << text;
  // "Delta %" is one character wider than "+50.0%"; "predict ms" five wider than "0.750".
  EXPECT_NE(text.find("minFDE6  2.0000  3.0000  +1.0000   +50.0%"), std::string::npos) << text;
  EXPECT_NE(text.find("scene-a  no           0.750   1.2500"), std::string::npos) << text;
  EXPECT_EQ(text.find("\nfailure      "), std::string::npos) << text;  // no failure field
}

TEST(SubmissionToTextTest, FailedShowsTheReason) {
  v1::Submission submission;
  submission.set_id(9);
  submission.set_status(v1::SUBMISSION_STATUS_FAILED);
  submission.set_failure_reason("scene 'x': the plugin crashed (SIGSEGV)");
  const std::string text = SubmissionToText(submission);
  EXPECT_EQ(text.rfind("submission 9  failed\n", 0), 0u) << text;
  EXPECT_NE(text.find("failure      scene 'x': the plugin crashed (SIGSEGV)\n"), std::string::npos)
      << text;
}

TEST(SubmissionListTest, OneLinePerSubmission) {
  v1::ListSubmissionsResponse list;
  list.set_total(4);
  *list.add_submissions() = FinishedSubmission();
  v1::Submission* queued = list.add_submissions();
  queued->set_id(6);
  queued->set_suite("a2-to-wo-joint");
  queued->set_status(v1::SUBMISSION_STATUS_QUEUED);
  const std::string table = SubmissionListToTable(list);
  EXPECT_EQ(table.rfind("2 of 4 submissions\n", 0), 0u) << table;
  EXPECT_NE(table.find(" 5  a2-to-wo-marginal  plugin       finished  constant_velocity 1.0"),
            std::string::npos)
      << table;
  EXPECT_NE(table.find(" 6  a2-to-wo-joint     unspecified  queued    -"), std::string::npos)
      << table;
  const nlohmann::ordered_json json = SubmissionListToJson(list);
  EXPECT_EQ(json["total"], 4);
  ASSERT_EQ(json["submissions"].size(), 2u);
  EXPECT_EQ(json["submissions"][1]["status"], "queued");
}

}  // namespace
}  // namespace trajbench::cli
