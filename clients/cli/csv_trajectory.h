// Reading a sampled trajectory from CSV: rows `t,x,y` or `t,x,y,vx,vy` (seconds, metres, m/s).
// An optional first header line (any line whose first field is not a number), blank lines and
// lines starting with '#' are skipped. Every data row must have the same number of fields.
#ifndef TRAJBENCH_CLIENTS_CLI_CSV_TRAJECTORY_H_
#define TRAJBENCH_CLIENTS_CLI_CSV_TRAJECTORY_H_

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"

namespace trajbench::cli {

struct CsvTrajectory {
  Eigen::VectorXd times;
  Eigen::Matrix<double, Eigen::Dynamic, 2> positions;
  bool has_velocity = false;
  Eigen::Matrix<double, Eigen::Dynamic, 2> velocities;  // empty unless has_velocity
};

// Parses CSV text; `source` names it in error messages ("FILE:LINE: what is wrong"). Errors: a
// row with a field count other than 3 or 5 or different from the first row, a field that is not a
// finite number, times that do not strictly increase, fewer than two rows.
absl::StatusOr<CsvTrajectory> ParseCsvTrajectory(std::string_view text, std::string_view source);

// Reads and parses a file; unreadable files are reported with their path.
absl::StatusOr<CsvTrajectory> ReadCsvTrajectory(const std::string& path);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_CSV_TRAJECTORY_H_
