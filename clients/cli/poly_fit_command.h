// `trajbench poly fit`: fit a Bernstein curve to a CSV trajectory and report control points, the
// average fit error and evenly spaced samples with velocities and accelerations.
#ifndef TRAJBENCH_CLIENTS_CLI_POLY_FIT_COMMAND_H_
#define TRAJBENCH_CLIENTS_CLI_POLY_FIT_COMMAND_H_

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "absl/status/statusor.h"
#include "clients/cli/csv_trajectory.h"

namespace trajbench::cli {

struct PolyFitRequest {
  // ls: least squares at tau = (t - t0) / (t1 - t0).
  // bayes: Bayesian regression, first control point fixed at the first sample, the kinematic
  //        prior of trajectory_prior.h and isotropic noise `sigma`.
  // tls: total least squares of the path (geometry only: each point gets its own tau, and the
  //      curve is laid over [t0, t1] linearly in tau, so its derivatives assume tau ~ t).
  // track: the control-point Kalman tracker (degree 5 only) with its window set to t1 - t0.
  std::string method = "ls";
  int degree = 5;
  int samples = 11;    // evenly spaced over [t0, t1], endpoints included
  double sigma = 0.1;  // position noise [m] for bayes / track
};

// Fits and returns {"degree", "method", "t0", "t1", "control_points", "afe", "afe_longitudinal",
// "afe_lateral", "samples": [{"t", "x", "y", "vx", "vy", "ax", "ay"}]}; derivatives are in m/s and
// m/s^2. Errors name the bad option or what the fit rejected.
absl::StatusOr<nlohmann::json> PolyFit(const CsvTrajectory& trajectory,
                                       const PolyFitRequest& request);

// A human-readable rendering of PolyFit's result.
std::string FormatPolyFit(const nlohmann::json& result);

// Registers `poly fit` under `app`; the callback stores its exit code in `exit_code`.
void AddPolyCommand(CLI::App& app, int& exit_code);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_POLY_FIT_COMMAND_H_
