#include "clients/cli/score_command.h"

#include <archive.h>
#include <archive_entry.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "clients/cli/app.h"
#include "datasets/waymo/motion_submission.h"
#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/scoring/score_pipeline.h"

namespace trajbench::cli {
namespace {

using ::testing::HasSubstr;

// The real sample files: ../shared/data/wo/SOURCES.md (one scenario, 637f20cafde22ff8, and a
// Sim Agents submission of 32 rollouts for it).
constexpr char kWoScenario[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";
constexpr char kWoSubmission[] = "../shared/data/wo/test_submission.binproto";

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

bool SamplesPresent() {
  return std::filesystem::exists(kWoScenario) && std::filesystem::exists(kWoSubmission);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A gzip-compressed tar holding a README and `bytes` as `entry_name`, written with libarchive.
void WriteSubmissionTarGz(const std::string& path, const std::string& entry_name,
                          const std::string& bytes) {
  struct archive* writer = archive_write_new();
  ASSERT_EQ(archive_write_add_filter_gzip(writer), ARCHIVE_OK);
  ASSERT_EQ(archive_write_set_format_pax_restricted(writer), ARCHIVE_OK);
  ASSERT_EQ(archive_write_open_filename(writer, path.c_str()), ARCHIVE_OK);
  const std::string readme = "method description";
  for (const auto& [name, data] : std::vector<std::pair<std::string, std::string>>{
           {"README.txt", readme}, {entry_name, bytes}}) {
    struct archive_entry* header = archive_entry_new();
    archive_entry_set_pathname(header, name.c_str());
    archive_entry_set_filetype(header, AE_IFREG);
    archive_entry_set_perm(header, 0644);
    archive_entry_set_size(header, static_cast<la_int64_t>(data.size()));
    ASSERT_EQ(archive_write_header(writer, header), ARCHIVE_OK);
    ASSERT_EQ(archive_write_data(writer, data.data(), data.size()),
              static_cast<la_ssize_t>(data.size()));
    archive_entry_free(header);
  }
  ASSERT_EQ(archive_write_close(writer), ARCHIVE_OK);
  archive_write_free(writer);
}

// A structurally valid submission (32 joint scenes of one 80-step trajectory) for `scenario_id`.
std::string SubmissionFor(const std::string& scenario_id) {
  waymo::SimAgentsSubmission submission;
  submission.submission_type = 1;
  waymo::SimAgentsScenarioRollouts& rollouts = submission.scenario_rollouts.emplace_back();
  rollouts.scenario_id = scenario_id;
  for (int scene = 0; scene < waymo::kSimAgentsJointScenes; ++scene) {
    waymo::SimAgentsTrajectory& trajectory =
        rollouts.joint_scenes.emplace_back().trajectories.emplace_back();
    trajectory.object_id = 1;
    trajectory.x.assign(waymo::kSimAgentsSteps, 1.0f);
    trajectory.y.assign(waymo::kSimAgentsSteps, 2.0f);
    trajectory.z.assign(waymo::kSimAgentsSteps, 0.0f);
    trajectory.heading.assign(waymo::kSimAgentsSteps, 0.0f);
  }
  return waymo::EncodeSimAgentsSubmission(submission);
}

// A second, small truth shard whose only scenario ("extra-scenario") no submission covers.
std::string WriteExtraTruthShard() {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = "extra-scenario";
  raw.timestamps_seconds = {0.0, 0.1};
  raw.current_step = 1;
  scene::RawTrack& track = raw.tracks.emplace_back();
  track.native_id = "1";
  track.numeric_id = 1;
  track.native_type = "TYPE_VEHICLE";
  track.type = scene::AgentType::kVehicle;
  track.states.resize(2);
  track.states[1].valid = true;
  raw.ego_track_index = 0;
  const std::string path = TempPath("score_extra_truth.tfrecord");
  EXPECT_TRUE(waymo::WriteWoScenarioFile({raw}, path).ok());
  return path;
}

scoring::ScoreOptions SampleOptions(const std::string& submission) {
  scoring::ScoreOptions options;
  options.format = scoring::ScoreFormat::kWaymoSimAgents;
  options.truth_paths = {kWoScenario};
  options.submission_paths = {submission};
  options.config = "2025";
  return options;
}

double Metametric(const scoring::ScoreResult& result) { return result.metrics.at("metametric"); }

TEST(ScoreTest, RealSubmissionAsBinprotoAndAsTarGzScoresAlike) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  absl::StatusOr<scoring::ScoreResult> plain = scoring::RunScore(SampleOptions(kWoSubmission));
  ASSERT_TRUE(plain.ok()) << plain.status();
  EXPECT_EQ(plain->scenarios, 1);
  EXPECT_EQ(plain->truth_scenarios, 1);
  EXPECT_EQ(plain->missing_scenarios, 0);
  // The meta metric is a weighted sum of likelihoods in (0, 1] with weights summing to 1
  // (reference/waymo.md section 4, 2025 column); linear extrapolation is far from a perfect 1.
  const double metametric = Metametric(*plain);
  EXPECT_GT(metametric, 0.0);
  EXPECT_LT(metametric, 1.0);

  const std::string archive = TempPath("score_submission.tar.gz");
  WriteSubmissionTarGz(archive, "submission/test_submission.binproto-00000-of-00001",
                       ReadFile(kWoSubmission));
  scoring::ScoreOptions archived_options = SampleOptions(archive);
  archived_options.threads = 2;
  absl::StatusOr<scoring::ScoreResult> archived = scoring::RunScore(archived_options);
  std::remove(archive.c_str());
  ASSERT_TRUE(archived.ok()) << archived.status();
  EXPECT_EQ(archived->scenarios, 1);
  // Same bytes, same scene: the same float32 computation.
  EXPECT_EQ(Metametric(*archived), metametric);
}

TEST(ScoreTest, JsonOutputOfTheCommandHasTheWaymoFields) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  std::vector<std::string> arguments = {
      "trajbench",    "score",       "--truth",  kWoScenario,
      "--submission", kWoSubmission, "--format", "waymo-sim-agents",
      "--config",     "2024",        "--json"};
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  testing::internal::CaptureStdout();
  const int exit_code = RunApp(static_cast<int>(argv.size()), argv.data());
  const std::string output = testing::internal::GetCapturedStdout();
  ASSERT_EQ(exit_code, 0);
  const nlohmann::json json = nlohmann::json::parse(output);
  EXPECT_EQ(json["format"], "waymo-sim-agents");
  EXPECT_EQ(json["config"], "2024");
  EXPECT_EQ(json["scenarios"], 1);
  const nlohmann::json& metrics = json["metrics"];
  for (const char* key : {"metametric", "kinematic_metrics", "interactive_metrics",
                          "map_based_metrics", "linear_speed_likelihood",
                          "collision_indication_likelihood", "distance_to_road_edge_likelihood",
                          "min_average_displacement_error", "simulated_collision_rate"}) {
    EXPECT_TRUE(metrics.contains(key)) << key;
  }
  EXPECT_GT(metrics["metametric"].get<double>(), 0.0);
  EXPECT_LT(metrics["metametric"].get<double>(), 1.0);
  // One scenario: every bootstrap replicate draws it, so the interval is the value itself.
  const nlohmann::json& interval = json["intervals95"]["metametric"];
  ASSERT_EQ(interval.size(), 2u);
  EXPECT_EQ(interval[0].get<double>(), metrics["metametric"].get<double>());
  EXPECT_EQ(interval[1].get<double>(), metrics["metametric"].get<double>());
  EXPECT_TRUE(json["subset_ids"].empty());
}

TEST(ScoreTest, MissingTruthScenarioFailsUnlessAllowed) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  const std::string extra = WriteExtraTruthShard();
  scoring::ScoreOptions options = SampleOptions(kWoSubmission);
  options.truth_paths = {kWoScenario, extra};
  absl::StatusOr<scoring::ScoreResult> strict = scoring::RunScore(options);
  ASSERT_FALSE(strict.ok());
  EXPECT_EQ(strict.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(strict.status().message()), HasSubstr("1 of 2"));
  EXPECT_THAT(std::string(strict.status().message()), HasSubstr("extra-scenario"));

  options.allow_missing = true;
  absl::StatusOr<scoring::ScoreResult> allowed = scoring::RunScore(options);
  std::remove(extra.c_str());
  ASSERT_TRUE(allowed.ok()) << allowed.status();
  EXPECT_EQ(allowed->truth_scenarios, 2);
  EXPECT_EQ(allowed->missing_scenarios, 1);
  EXPECT_EQ(allowed->scenarios, 1);
}

TEST(ScoreTest, SubmissionScenarioWithoutTruthIsNamed) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario is absent";
  const std::string submission = TempPath("score_unknown.binproto");
  WriteFile(submission, SubmissionFor("no-such-scenario"));
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(SampleOptions(submission));
  std::remove(submission.c_str());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(result.status().message()), HasSubstr("no-such-scenario"));
  EXPECT_THAT(std::string(result.status().message()), HasSubstr(submission));
}

TEST(ScoreTest, DuplicateSubmissionScenarioNamesBothShards) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  const std::string copy = TempPath("score_copy.binproto");
  WriteFile(copy, ReadFile(kWoSubmission));
  scoring::ScoreOptions options = SampleOptions(kWoSubmission);
  options.submission_paths = {kWoSubmission, copy};
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(options);
  std::remove(copy.c_str());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
  const std::string message(result.status().message());
  EXPECT_THAT(message, HasSubstr("637f20cafde22ff8"));
  EXPECT_THAT(message, HasSubstr(kWoSubmission));
  EXPECT_THAT(message, HasSubstr(copy));
}

TEST(ScoreTest, RolloutsThatDoNotMatchTheTruthAreNamed) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario is absent";
  // The real scenario has 50 objects valid at step 10 (reference/waymo.md section 6); rollouts of
  // a single object with id 1 cannot match them.
  const std::string submission = TempPath("score_mismatch.binproto");
  WriteFile(submission, SubmissionFor("637f20cafde22ff8"));
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(SampleOptions(submission));
  std::remove(submission.c_str());
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(result.status().message()),
              HasSubstr("scenario '637f20cafde22ff8' of " + submission));
}

TEST(ScoreTest, C500OfOneScenarioIsThatScenario) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  // C500 keeps all scenes when there are fewer than 500, so the score equals the full one.
  absl::StatusOr<scoring::ScoreResult> all = scoring::RunScore(SampleOptions(kWoSubmission));
  scoring::ScoreOptions options = SampleOptions(kWoSubmission);
  options.subset = scoring::ScoreSubset::kC500;
  absl::StatusOr<scoring::ScoreResult> c500 = scoring::RunScore(options);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_TRUE(c500.ok()) << c500.status();
  EXPECT_EQ(c500->subset_scenarios, 1);
  EXPECT_EQ(Metametric(*c500), Metametric(*all));
}

TEST(ScoreTest, ArchiveWithoutShardIsAnError) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario is absent";
  const std::string archive = TempPath("score_no_shard.tar.gz");
  WriteSubmissionTarGz(archive, "notes.txt", "no shard here");
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(SampleOptions(archive));
  std::remove(archive.c_str());
  ASSERT_FALSE(result.ok());
  EXPECT_THAT(std::string(result.status().message()), HasSubstr(archive));
}

TEST(ScoreTest, PerfectMotionPredictionHasNoError) {
  if (!std::filesystem::exists(kWoScenario)) {
    GTEST_SKIP() << "skipped: the WO sample scenario is absent";
  }
  absl::StatusOr<std::vector<scene::RawScene>> scenes = waymo::ReadWoScenarioFile(kWoScenario);
  ASSERT_TRUE(scenes.ok()) << scenes.status();
  const scene::RawScene& truth = scenes->front();
  // One trajectory per track to predict that copies the logged future at the 16 points of the
  // challenge (track steps 15, 20, ..., 90): every error is the float32 rounding of the
  // coordinates (|x|, |y| < 10^4 m, so below 10^-3 m), no object misses, and every bucket's AP is
  // 1 (all samples are true positives and each object is one ground truth).
  waymo::MotionSubmission submission;
  submission.submission_type = 1;
  waymo::MotionScenarioPredictions& scenario = submission.scenarios.emplace_back();
  scenario.scenario_id = truth.scenario_id;
  for (const scene::RawRequiredPrediction& required : truth.tracks_to_predict) {
    const scene::RawTrack& track = truth.tracks[static_cast<size_t>(required.track_index)];
    waymo::MotionObjectPrediction& object = scenario.objects.emplace_back();
    object.object_id = static_cast<int32_t>(track.numeric_id);
    waymo::MotionScoredTrajectory& trajectory = object.trajectories.emplace_back();
    trajectory.confidence = 1.0f;
    for (int point = 0; point < waymo::kMotionPoints; ++point) {
      const scene::RawState& state = track.states[static_cast<size_t>(15 + 5 * point)];
      trajectory.x.push_back(static_cast<float>(state.x));
      trajectory.y.push_back(static_cast<float>(state.y));
    }
  }
  const std::string path = TempPath("score_motion.binproto");
  WriteFile(path, waymo::EncodeMotionSubmission(submission));
  scoring::ScoreOptions options = SampleOptions(path);
  options.format = scoring::ScoreFormat::kWaymoMotion;
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(options);
  std::remove(path.c_str());
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->scenarios, 1);
  EXPECT_NEAR(result->metrics.at("waymo.minADE"), 0.0, 1e-3);
  EXPECT_NEAR(result->metrics.at("waymo.minFDE"), 0.0, 1e-3);
  EXPECT_EQ(result->metrics.at("waymo.miss_rate"), 0.0);
  EXPECT_NEAR(result->metrics.at("waymo.mAP"), 1.0, 1e-9);
}

TEST(ScoreTest, EmptySubsetIsAnError) {
  if (!SamplesPresent()) GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  // R20P of one scenario takes floor((1 + 2) / 5) = 0 scenarios.
  scoring::ScoreOptions options = SampleOptions(kWoSubmission);
  options.subset = scoring::ScoreSubset::kR20P;
  absl::StatusOr<scoring::ScoreResult> result = scoring::RunScore(options);
  EXPECT_EQ(result.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(std::string(result.status().message()), HasSubstr("r20p"));
}

TEST(ScoreFormatTest, NamesRoundTripAndUnknownOnesFail) {
  for (scoring::ScoreFormat format :
       {scoring::ScoreFormat::kWaymoSimAgents, scoring::ScoreFormat::kWaymoMotion,
        scoring::ScoreFormat::kArgoverse2}) {
    absl::StatusOr<scoring::ScoreFormat> parsed =
        scoring::ParseScoreFormat(scoring::ScoreFormatName(format));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, format);
  }
  EXPECT_FALSE(scoring::ParseScoreFormat("waymo").ok());
  EXPECT_FALSE(scoring::ParseScoreSubset("c100").ok());
}

TEST(FormatScoreTableTest, AlignsKeysAndOrdersWaymoFieldsFirst) {
  scoring::ScoreResult result;
  result.config = "2025";
  result.scenarios = 2;
  result.truth_scenarios = 2;
  result.metrics = {{"zeta", 0.25}, {"kinematic_metrics", 0.5}, {"metametric", 0.75}};
  result.intervals = {{"metametric", {0.5, 0.875}}};
  // The longest key is "missing_scenarios" (17 characters): values start at column 19.
  EXPECT_EQ(FormatScoreTable(result),
            "format             waymo-sim-agents\n"
            "config             2025\n"
            "subset             all\n"
            "scenarios          2\n"
            "truth_scenarios    2\n"
            "missing_scenarios  0\n"
            "metametric         0.750000  [0.500000, 0.875000]\n"
            "kinematic_metrics  0.500000\n"
            "zeta               0.250000\n");
}

}  // namespace
}  // namespace trajbench::cli
