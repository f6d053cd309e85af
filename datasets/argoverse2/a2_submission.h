// Argoverse 2 motion-forecasting submissions (reference/argoverse2.md section 3): a parquet table
// with one row per (scenario, track, world) and the columns scenario_id (string), track_id
// (string), probability (double or float), predicted_trajectory_x and predicted_trajectory_y
// (lists of the future positions, 60 in the challenge).
//
// Reading groups the rows by scenario (first appearance order) and, inside a scenario, by track;
// the k-th row of a track is world k. Checks (InvalidArgument naming the file, the row and the
// scenario / track): every column present with its type and no nulls; every track of a scenario
// has the same number of worlds; a world has the same probability on every track (multi-world) —
// within 1e-6; probabilities finite, in [0, 1] and summing to 1 per scenario within 1e-3 over the
// worlds; both lists of a row have `num_steps` finite values; (scenario, track) not repeated
// after another track began. The single-agent challenge is the case of one track per scenario.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_SUBMISSION_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_SUBMISSION_H_

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_table.h"

namespace trajbench::argoverse2 {

inline constexpr int kA2SubmissionSteps = 60;

struct A2TrackForecast {
  std::string track_id;
  // One entry per world: num_steps positions each.
  std::vector<std::vector<double>> x;
  std::vector<std::vector<double>> y;
};

struct A2ScenarioForecast {
  std::string scenario_id;
  std::vector<double> probabilities;  // one per world
  std::vector<A2TrackForecast> tracks;
};

struct A2Submission {
  std::vector<A2ScenarioForecast> scenarios;
};

absl::StatusOr<A2Submission> A2SubmissionFromTable(const ParquetTable& table,
                                                   int num_steps = kA2SubmissionSteps);
absl::StatusOr<A2Submission> ReadA2Submission(const std::string& path,
                                              int num_steps = kA2SubmissionSteps);

// The table of a submission (rows ordered scenario, track, world; probability repeated on every
// track of a world); the inverse of A2SubmissionFromTable.
ParquetTable A2SubmissionToTable(const A2Submission& submission);
absl::Status WriteA2Submission(const A2Submission& submission, const std::string& path);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_SUBMISSION_H_
