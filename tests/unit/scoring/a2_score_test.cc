#include "server/scoring/a2_score.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_submission.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::scoring {
namespace {

using ::testing::HasSubstr;

// The real A2 sample (../shared/data/a2/SOURCES.md).
constexpr char kA2Dir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";
constexpr int kFirstFutureStep = 50;
constexpr int kFutureSteps = 60;

// World 0 = the logged future of each track, world 1 = the same shifted by (3, 4) m, i.e. 5 m
// off at every step.
argoverse2::A2ScenarioForecast LoggedAndShifted(const scene::RawScene& raw,
                                                const std::vector<int>& tracks) {
  argoverse2::A2ScenarioForecast forecast;
  forecast.scenario_id = raw.scenario_id;
  forecast.probabilities = {0.3, 0.7};
  for (int t : tracks) {
    argoverse2::A2TrackForecast track;
    track.track_id = raw.tracks[t].native_id;
    for (const double shift : {0.0, 1.0}) {
      std::vector<double> x, y;
      for (int step = kFirstFutureStep; step < kFirstFutureStep + kFutureSteps; ++step) {
        x.push_back(raw.tracks[t].states[step].x + 3.0 * shift);
        y.push_back(raw.tracks[t].states[step].y + 4.0 * shift);
      }
      track.x.push_back(x);
      track.y.push_back(y);
    }
    forecast.tracks.push_back(track);
  }
  return forecast;
}

std::string WriteSubmission(const argoverse2::A2ScenarioForecast& forecast,
                            const std::string& name) {
  const std::string path = testing::TempDir() + "/" + name;
  argoverse2::A2Submission submission;
  submission.scenarios.push_back(forecast);
  EXPECT_TRUE(argoverse2::WriteA2Submission(submission, path).ok());
  return path;
}

ScoreOptions A2Options(const std::string& submission) {
  ScoreOptions options;
  options.format = ScoreFormat::kArgoverse2;
  options.truth_paths = {kA2Dir};
  options.submission_paths = {submission};
  options.threads = 2;
  return options;
}

TEST(ScoreA2Test, SingleAgentForecastOfTheFocalTrack) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  auto raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();
  const std::string path =
      WriteSubmission(LoggedAndShifted(*raw, {raw->focal_track_index}), "a2_single.parquet");
  ScoreResult result;
  const absl::Status status = ScoreA2Submissions(A2Options(path), {}, &result);
  std::remove(path.c_str());
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_EQ(result.scenarios, 1);
  // The best of the two worlds is exact; the most probable one (p 0.7) is 5 m off everywhere.
  EXPECT_NEAR(result.metrics.at("minADE6"), 0.0, 1e-9);
  EXPECT_NEAR(result.metrics.at("minFDE6"), 0.0, 1e-9);
  EXPECT_EQ(result.metrics.at("MR6"), 0.0);
  EXPECT_NEAR(result.metrics.at("minADE1"), 5.0, 1e-9);
  EXPECT_NEAR(result.metrics.at("minFDE1"), 5.0, 1e-9);
  EXPECT_EQ(result.metrics.at("MR1"), 1.0);
  EXPECT_NEAR(result.metrics.at("a2.minADE6"), 0.0, 1e-9);
  // brier-minFDE = 0 + (1 - 0.3)^2.
  EXPECT_NEAR(result.metrics.at("a2.brierMinFDE6"), 0.49, 1e-9);
}

TEST(ScoreA2Test, MultiWorldForecastOfTheScoredTracks) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  auto raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();
  const std::vector<int> scored = scene::ScoredTrackIndices(*raw);
  ASSERT_GT(scored.size(), 1u) << "the sample needs several scored tracks for this test";
  const std::string path = WriteSubmission(LoggedAndShifted(*raw, scored), "a2_multi.parquet");
  ScoreResult result;
  const absl::Status status = ScoreA2Submissions(A2Options(path), {}, &result);
  std::remove(path.c_str());
  ASSERT_TRUE(status.ok()) << status;
  EXPECT_NEAR(result.metrics.at("avgMinFDE6"), 0.0, 1e-9);
  EXPECT_NEAR(result.metrics.at("minSADE6"), 0.0, 1e-9);
  EXPECT_EQ(result.metrics.at("actorMR6"), 0.0);
  EXPECT_NEAR(result.metrics.at("minSADE1"), 5.0, 1e-9);
  EXPECT_NEAR(result.metrics.at("avgBrierMinFDE6"), 0.49, 1e-9);
}

TEST(ScoreA2Test, NamesWhatDoesNotFit) {
  if (!std::filesystem::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  auto raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();

  argoverse2::A2ScenarioForecast unknown = LoggedAndShifted(*raw, {raw->focal_track_index});
  unknown.scenario_id = "not-a-scenario";
  std::string path = WriteSubmission(unknown, "a2_unknown.parquet");
  ScoreResult result;
  absl::Status status = ScoreA2Submissions(A2Options(path), {}, &result);
  std::remove(path.c_str());
  EXPECT_EQ(status.code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(status.message()), HasSubstr("'not-a-scenario'"));

  // The ego track alone is a single-agent forecast of a track that is not the focal one.
  const int other = raw->ego_track_index;
  ASSERT_NE(other, raw->focal_track_index);
  path = WriteSubmission(LoggedAndShifted(*raw, {other}), "a2_not_focal.parquet");
  result = ScoreResult();
  status = ScoreA2Submissions(A2Options(path), {}, &result);
  EXPECT_THAT(std::string(status.message()), HasSubstr("is not the focal track"));

  ScoreOptions c500 = A2Options(path);
  c500.subset = ScoreSubset::kC500;
  result = ScoreResult();
  EXPECT_THAT(std::string(ScoreA2Submissions(c500, {}, &result).message()), HasSubstr("c500"));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace trajbench::scoring
