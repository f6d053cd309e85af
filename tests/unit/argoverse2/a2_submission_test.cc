#include "datasets/argoverse2/a2_submission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "datasets/argoverse2/parquet_writer.h"

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

// A 3-step forecast whose values encode (scenario, track, world) so that misplaced rows show.
std::vector<double> Values(int scenario, int track, int world, double axis) {
  return {scenario * 100 + track * 10 + world + axis, 1.5, -2.25};
}

// Scenario "s0": tracks "1" and "2", worlds with p 0.25 / 0.75; scenario "s1": track "7", one
// world with p 1.
A2Submission TwoScenarios() {
  A2Submission submission;
  A2ScenarioForecast s0{"s0", {0.25, 0.75}, {}};
  for (int track = 0; track < 2; ++track) {
    A2TrackForecast forecast{track == 0 ? "1" : "2", {}, {}};
    for (int world = 0; world < 2; ++world) {
      forecast.x.push_back(Values(0, track, world, 0.0));
      forecast.y.push_back(Values(0, track, world, 0.5));
    }
    s0.tracks.push_back(forecast);
  }
  A2ScenarioForecast s1{
      "s1", {1.0}, {A2TrackForecast{"7", {Values(1, 0, 0, 0.0)}, {Values(1, 0, 0, 0.5)}}}};
  submission.scenarios = {s0, s1};
  return submission;
}

// The table of rows (scenario, track, probability, x, y), in the given order.
struct Row {
  std::string scenario;
  std::string track;
  double probability;
  std::vector<double> x;
  std::vector<double> y;
};

ParquetTable TableOf(const std::vector<Row>& rows) {
  std::vector<std::optional<std::string>> scenarios, tracks;
  std::vector<std::optional<double>> probabilities;
  std::vector<std::vector<double>> xs, ys;
  for (const Row& row : rows) {
    scenarios.emplace_back(row.scenario);
    tracks.emplace_back(row.track);
    probabilities.emplace_back(row.probability);
    xs.push_back(row.x);
    ys.push_back(row.y);
  }
  ParquetTable table;
  table.source = "test.parquet";
  table.num_rows = static_cast<int64_t>(rows.size());
  table.columns.push_back(MakeStringColumn("scenario_id", scenarios, true));
  table.columns.push_back(MakeStringColumn("track_id", tracks, true));
  table.columns.push_back(MakeDoubleColumn("probability", probabilities, true));
  table.columns.push_back(MakeDoubleListColumn("predicted_trajectory_x", xs));
  table.columns.push_back(MakeDoubleListColumn("predicted_trajectory_y", ys));
  return table;
}

void ExpectEqual(const A2Submission& a, const A2Submission& b) {
  ASSERT_EQ(a.scenarios.size(), b.scenarios.size());
  for (size_t s = 0; s < a.scenarios.size(); ++s) {
    EXPECT_EQ(a.scenarios[s].scenario_id, b.scenarios[s].scenario_id);
    EXPECT_EQ(a.scenarios[s].probabilities, b.scenarios[s].probabilities);
    ASSERT_EQ(a.scenarios[s].tracks.size(), b.scenarios[s].tracks.size());
    for (size_t t = 0; t < a.scenarios[s].tracks.size(); ++t) {
      EXPECT_EQ(a.scenarios[s].tracks[t].track_id, b.scenarios[s].tracks[t].track_id);
      EXPECT_EQ(a.scenarios[s].tracks[t].x, b.scenarios[s].tracks[t].x);
      EXPECT_EQ(a.scenarios[s].tracks[t].y, b.scenarios[s].tracks[t].y);
    }
  }
}

TEST(A2Submission, RoundTripsThroughAParquetFile) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "trajbench_a2_submission_test.parquet").string();
  ASSERT_TRUE(WriteA2Submission(TwoScenarios(), path).ok());
  auto read = ReadA2Submission(path, 3);
  std::filesystem::remove(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ExpectEqual(*read, TwoScenarios());
}

TEST(A2Submission, RowsOfOneTrackAreItsWorldsInOrder) {
  // World rows of track "1" then of track "2"; scenario rows may interleave with another
  // scenario's rows.
  auto read =
      A2SubmissionFromTable(TableOf({{"s0", "1", 0.25, Values(0, 0, 0, 0), Values(0, 0, 0, 0.5)},
                                     {"s1", "7", 1.0, Values(1, 0, 0, 0), Values(1, 0, 0, 0.5)},
                                     {"s0", "1", 0.75, Values(0, 0, 1, 0), Values(0, 0, 1, 0.5)},
                                     {"s0", "2", 0.25, Values(0, 1, 0, 0), Values(0, 1, 0, 0.5)},
                                     {"s0", "2", 0.75, Values(0, 1, 1, 0), Values(0, 1, 1, 0.5)}}),
                            3);
  ASSERT_TRUE(read.ok()) << read.status();
  ExpectEqual(*read, TwoScenarios());
}

TEST(A2Submission, RejectsInconsistentWorlds) {
  auto status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 0.25, Values(0, 0, 0, 0), Values(0, 0, 0, 0)},
                                     {"s0", "1", 0.75, Values(0, 0, 1, 0), Values(0, 0, 1, 0)},
                                     {"s0", "2", 0.30, Values(0, 1, 0, 0), Values(0, 1, 0, 0)},
                                     {"s0", "2", 0.70, Values(0, 1, 1, 0), Values(0, 1, 1, 0)}}),
                            3)
          .status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("row 2 (scenario s0, track 2)"));
  EXPECT_THAT(status.message(), HasSubstr("differs from the first track's 0.25"));

  status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 0.25, Values(0, 0, 0, 0), Values(0, 0, 0, 0)},
                                     {"s0", "1", 0.75, Values(0, 0, 1, 0), Values(0, 0, 1, 0)},
                                     {"s0", "2", 0.25, Values(0, 1, 0, 0), Values(0, 1, 0, 0)}}),
                            3)
          .status();
  EXPECT_THAT(status.message(), HasSubstr("track 2 has 1 worlds, the first track 2"));

  status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 0.25, Values(0, 0, 0, 0), Values(0, 0, 0, 0)},
                                     {"s0", "2", 0.25, Values(0, 1, 0, 0), Values(0, 1, 0, 0)},
                                     {"s0", "1", 0.75, Values(0, 0, 1, 0), Values(0, 0, 1, 0)}}),
                            3)
          .status();
  EXPECT_THAT(status.message(), HasSubstr("row 2 (scenario s0, track 1)"));
  EXPECT_THAT(status.message(), HasSubstr("not contiguous"));
}

TEST(A2Submission, ChecksProbabilities) {
  auto status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 0.25, Values(0, 0, 0, 0), Values(0, 0, 0, 0)},
                                     {"s0", "1", 0.70, Values(0, 0, 1, 0), Values(0, 0, 1, 0)}}),
                            3)
          .status();
  EXPECT_THAT(status.message(), HasSubstr("scenario s0: world probabilities sum to 0.95"));

  status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 1.5, Values(0, 0, 0, 0), Values(0, 0, 0, 0)}}), 3)
          .status();
  EXPECT_THAT(status.message(), HasSubstr("probability 1.5 is not in [0, 1]"));
}

TEST(A2Submission, ChecksTrajectories) {
  auto status =
      A2SubmissionFromTable(TableOf({{"s0", "1", 1.0, {1.0, 2.0}, {1.0, 2.0}}}), 3).status();
  EXPECT_THAT(status.message(), HasSubstr("has 2 x and 2 y values, expected 3"));

  const double nan = std::numeric_limits<double>::quiet_NaN();
  status = A2SubmissionFromTable(TableOf({{"s0", "1", 1.0, {1.0, 2.0, 3.0}, {1.0, nan, 3.0}}}), 3)
               .status();
  EXPECT_THAT(status.message(), HasSubstr("row 0 (scenario s0, track 1): position 1"));
  EXPECT_THAT(status.message(), HasSubstr("not finite"));

  ParquetTable no_x = TableOf({{"s0", "1", 1.0, {1, 2, 3}, {1, 2, 3}}});
  no_x.columns.erase(no_x.columns.begin() + 3);
  EXPECT_THAT(A2SubmissionFromTable(no_x, 3).status().message(),
              HasSubstr("no column predicted_trajectory_x"));
}

TEST(A2Submission, RejectsNulls) {
  ParquetTable table = TableOf({{"s0", "1", 1.0, {1, 2, 3}, {1, 2, 3}}});
  table.columns[1] = MakeStringColumn("track_id", {std::nullopt});
  EXPECT_THAT(A2SubmissionFromTable(table, 3).status().message(), HasSubstr("row 0"));
}

}  // namespace
}  // namespace trajbench::argoverse2
