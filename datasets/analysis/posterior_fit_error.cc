#include "datasets/analysis/posterior_fit_error.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "datasets/poly/fit_error.h"

namespace trajbench::analysis {

std::optional<poly::BernsteinCurve> PosteriorCurve(Type2Model& model,
                                                   const PreparedTrajectory& trajectory) {
  if (!std::isfinite(model.LogLikelihood(trajectory, false))) return std::nullopt;
  const int degree = model.degree();
  const Eigen::VectorXd& beta = model.posterior_mean();
  poly::ControlPoints points(degree + 1, 2);
  const Eigen::Vector2d start = trajectory.origin - beta.segment<2>(2 * degree);
  points.row(0) = start.transpose();
  for (int n = 1; n <= degree; ++n) {
    points.row(n) << start.x() + beta(n - 1), start.y() + beta(degree + n - 1);
  }
  return poly::BernsteinCurve(points, trajectory.times(0),
                              trajectory.times(trajectory.times.size() - 1));
}

FitErrorSummary PosteriorFitError(const Type2Parameters& parameters,
                                  std::span<const PreparedTrajectory> trajectories) {
  Type2Model model(parameters);
  FitErrorSummary summary;
  std::vector<double> per_trajectory;
  double samples = 0.0;
  for (const PreparedTrajectory& trajectory : trajectories) {
    const std::optional<poly::BernsteinCurve> curve = PosteriorCurve(model, trajectory);
    if (!curve) continue;
    const Eigen::Index steps = trajectory.offsets.cols();
    Eigen::Matrix<double, Eigen::Dynamic, 2> points(steps, 2);
    for (Eigen::Index t = 0; t < steps; ++t) {
      points.row(t) = (trajectory.origin + trajectory.offsets.col(t)).transpose();
    }
    const poly::FitError error = poly::ComputeFitError(*curve, trajectory.times, points);
    summary.mean += error.mean * steps;
    summary.longitudinal += error.longitudinal * steps;
    summary.lateral += error.lateral * steps;
    samples += static_cast<double>(steps);
    per_trajectory.push_back(error.mean);
  }
  summary.trajectories = static_cast<int>(per_trajectory.size());
  if (samples > 0) {
    summary.mean /= samples;
    summary.longitudinal /= samples;
    summary.lateral /= samples;
  }
  summary.p999 = Percentile(std::move(per_trajectory), 0.999);
  return summary;
}

double Percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lower = static_cast<std::size_t>(std::floor(position));
  const std::size_t upper = std::min(lower + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(lower);
  return values[lower] + fraction * (values[upper] - values[lower]);
}

}  // namespace trajbench::analysis
