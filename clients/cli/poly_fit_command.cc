#include "clients/cli/poly_fit_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"
#include "datasets/poly/control_point_tracker.h"
#include "datasets/poly/fit_error.h"
#include "datasets/poly/tls_fit.h"
#include "datasets/poly/tracking_noise.h"
#include "datasets/poly/trajectory_fit.h"
#include "datasets/poly/trajectory_prior.h"

namespace trajbench::cli {
namespace {

using poly::BernsteinCurve;

// Velocity noise of a tracked CSV trajectory: the thesis' value for non-ego agents.
constexpr double kTrackVelocitySigma = 3.0;

struct FitOutcome {
  BernsteinCurve curve;
  Eigen::VectorXd params;  // the curve parameter at which each sample was fitted
};

absl::StatusOr<FitOutcome> FitBayes(const CsvTrajectory& trajectory, const PolyFitRequest& request,
                                    double t0, double t1) {
  poly::BayesianFitOptions options;
  options.degree = request.degree;
  options.fix_first_point = true;
  options.prior_covariance = poly::KinematicTrajectoryPrior(request.degree, t1 - t0);
  const std::vector<Eigen::Matrix2d> noise(
      trajectory.times.size(), request.sigma * request.sigma * Eigen::Matrix2d::Identity());
  absl::StatusOr<poly::BayesianFit> fit =
      poly::FitBayesian(trajectory.times, trajectory.positions, noise, t0, t1, options);
  if (!fit.ok()) return fit.status();
  return FitOutcome{fit->curve, trajectory.times};
}

absl::StatusOr<FitOutcome> FitTrack(const CsvTrajectory& trajectory, const PolyFitRequest& request,
                                    double t0, double t1) {
  if (request.degree != poly::kTrackerDegree) {
    return absl::InvalidArgumentError(absl::StrCat("--method track tracks degree-",
                                                   poly::kTrackerDegree, " curves, not degree ",
                                                   request.degree));
  }
  const poly::TrackingNoiseModel noise =
      poly::TrackingNoiseModel::Isotropic(request.sigma, kTrackVelocitySigma);
  std::vector<poly::TrackerObservation> observations(trajectory.times.size());
  for (Eigen::Index i = 0; i < trajectory.times.size(); ++i) {
    poly::TrackerObservation& observation = observations[i];
    observation.time = trajectory.times(i);
    observation.valid = true;
    observation.position = trajectory.positions.row(i).transpose();
    observation.has_velocity = trajectory.has_velocity;
    if (trajectory.has_velocity) observation.velocity = trajectory.velocities.row(i).transpose();
    const double heading = std::atan2(observation.velocity.y(), observation.velocity.x());
    observation.covariance =
        noise.Covariance(observation.position, heading, Eigen::Vector2d::Zero(), 0.0,
                         i + 1 == trajectory.times.size());
  }
  poly::ControlPointTrackerOptions options;
  options.window = t1 - t0;
  options.initial_covariance = poly::DefaultTrackerInitialCovariance(options.window);
  absl::StatusOr<poly::TrackedHistory> tracked = poly::TrackHistory(observations, options);
  if (!tracked.ok()) return tracked.status();
  return FitOutcome{tracked->curve, trajectory.times};
}

// Total least squares finds its own tau per point; the curve is then laid over [t0, t1] with
// t = t0 + tau (t1 - t0), and each sample is compared with the curve at its own tau.
absl::StatusOr<FitOutcome> FitTls(const CsvTrajectory& trajectory, const PolyFitRequest& request,
                                  double t0, double t1) {
  poly::TlsFitOptions options;
  options.degree = request.degree;
  absl::StatusOr<poly::TlsFitResult> fit =
      poly::FitTotalLeastSquares(trajectory.positions, options);
  if (!fit.ok()) return fit.status();
  return FitOutcome{BernsteinCurve(fit->curve.control_points(), t0, t1),
                    (t0 + fit->taus.array() * (t1 - t0)).matrix()};
}

absl::StatusOr<FitOutcome> Fit(const CsvTrajectory& trajectory, const PolyFitRequest& request,
                               double t0, double t1) {
  if (request.method == "ls") {
    absl::StatusOr<BernsteinCurve> curve =
        poly::FitLeastSquares(trajectory.times, trajectory.positions, request.degree, t0, t1);
    if (!curve.ok()) return curve.status();
    return FitOutcome{*curve, trajectory.times};
  }
  if (request.method == "bayes") return FitBayes(trajectory, request, t0, t1);
  if (request.method == "tls") return FitTls(trajectory, request, t0, t1);
  if (request.method == "track") return FitTrack(trajectory, request, t0, t1);
  return absl::InvalidArgumentError(
      absl::StrCat("unknown --method '", request.method, "' (expected ls, bayes, tls or track)"));
}

}  // namespace

absl::StatusOr<nlohmann::json> PolyFit(const CsvTrajectory& trajectory,
                                       const PolyFitRequest& request) {
  if (request.degree < 1 || request.degree > poly::kMaxBernsteinDegree) {
    return absl::InvalidArgumentError(
        absl::StrCat("--degree ", request.degree, " is outside 1..", poly::kMaxBernsteinDegree));
  }
  if (request.samples < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("--samples ", request.samples, " must be at least 1"));
  }
  if (!(request.sigma > 0) || !std::isfinite(request.sigma)) {
    return absl::InvalidArgumentError(absl::StrCat("--sigma ", request.sigma, " must be positive"));
  }
  const double t0 = trajectory.times(0);
  const double t1 = trajectory.times(trajectory.times.size() - 1);
  absl::StatusOr<FitOutcome> outcome = Fit(trajectory, request, t0, t1);
  if (!outcome.ok()) return outcome.status();
  const BernsteinCurve& curve = outcome->curve;
  const poly::FitError error = poly::ComputeFitError(curve, outcome->params, trajectory.positions);

  nlohmann::json result;
  result["degree"] = curve.degree();
  result["method"] = request.method;
  result["t0"] = t0;
  result["t1"] = t1;
  nlohmann::json control_points = nlohmann::json::array();
  for (Eigen::Index i = 0; i < curve.control_points().rows(); ++i) {
    control_points.push_back({curve.control_points()(i, 0), curve.control_points()(i, 1)});
  }
  result["control_points"] = std::move(control_points);
  result["afe"] = error.mean;
  result["afe_longitudinal"] = error.longitudinal;
  result["afe_lateral"] = error.lateral;
  nlohmann::json samples = nlohmann::json::array();
  for (int i = 0; i < request.samples; ++i) {
    const double t =
        request.samples == 1 ? t0 : t0 + (t1 - t0) * i / static_cast<double>(request.samples - 1);
    const Eigen::Vector2d p = curve.Position(t);
    const Eigen::Vector2d v = curve.Velocity(t);
    const Eigen::Vector2d a = curve.Acceleration(t);
    samples.push_back({{"t", t},
                       {"x", p.x()},
                       {"y", p.y()},
                       {"vx", v.x()},
                       {"vy", v.y()},
                       {"ax", a.x()},
                       {"ay", a.y()}});
  }
  result["samples"] = std::move(samples);
  return result;
}

std::string FormatPolyFit(const nlohmann::json& result) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  out << "method " << result["method"].get<std::string>() << ", degree "
      << result["degree"].get<int>() << ", t in [" << result["t0"].get<double>() << ", "
      << result["t1"].get<double>() << "] s\n";
  out << "average fit error " << result["afe"].get<double>() << " m (longitudinal "
      << result["afe_longitudinal"].get<double>() << ", lateral "
      << result["afe_lateral"].get<double>() << ")\n";
  out << "control points [m]:\n";
  for (const auto& point : result["control_points"]) {
    out << "  (" << point[0].get<double>() << ", " << point[1].get<double>() << ")\n";
  }
  out << "samples:\n";
  out << std::setw(10) << "t" << std::setw(12) << "x" << std::setw(12) << "y" << std::setw(10)
      << "vx" << std::setw(10) << "vy" << std::setw(10) << "ax" << std::setw(10) << "ay"
      << "\n";
  for (const auto& sample : result["samples"]) {
    out << std::setw(10) << sample["t"].get<double>() << std::setw(12) << sample["x"].get<double>()
        << std::setw(12) << sample["y"].get<double>() << std::setw(10) << sample["vx"].get<double>()
        << std::setw(10) << sample["vy"].get<double>() << std::setw(10)
        << sample["ax"].get<double>() << std::setw(10) << sample["ay"].get<double>() << "\n";
  }
  return out.str();
}

void AddPolyCommand(CLI::App& app, int& exit_code) {
  CLI::App* poly = app.add_subcommand("poly", "Polynomial (Bernstein) representations");
  poly->require_subcommand(1);
  CLI::App* fit = poly->add_subcommand("fit", "Fit a Bernstein curve to a CSV trajectory");
  struct Options {
    std::string csv;
    bool json = false;
    PolyFitRequest request;
  };
  auto options = std::make_shared<Options>();
  fit->add_option("--csv", options->csv, "CSV file with rows t,x,y[,vx,vy]")->required();
  fit->add_option("--degree", options->request.degree, "Polynomial degree")->required();
  fit->add_option("--method", options->request.method, "ls | bayes | tls | track")
      ->check(CLI::IsMember({"ls", "bayes", "tls", "track"}))
      ->capture_default_str();
  fit->add_option("--samples", options->request.samples, "Number of evenly spaced samples")
      ->capture_default_str();
  fit->add_option("--sigma", options->request.sigma, "Position noise in metres (bayes, track)")
      ->capture_default_str();
  fit->add_flag("--json", options->json, "Print JSON");
  fit->callback([options, &exit_code] {
    absl::StatusOr<CsvTrajectory> trajectory = ReadCsvTrajectory(options->csv);
    if (!trajectory.ok()) {
      std::cerr << "trajbench poly fit: " << trajectory.status().message() << "\n";
      exit_code = 1;
      return;
    }
    absl::StatusOr<nlohmann::json> result = PolyFit(*trajectory, options->request);
    if (!result.ok()) {
      std::cerr << "trajbench poly fit: " << options->csv << ": " << result.status().message()
                << "\n";
      exit_code = 1;
      return;
    }
    std::cout << (options->json ? result->dump(2) + "\n" : FormatPolyFit(*result));
  });
}

}  // namespace trajbench::cli
