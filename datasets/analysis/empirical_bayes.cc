#include "datasets/analysis/empirical_bayes.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::analysis {

AdamOptions ThesisAdamOptions(scene::DatasetId dataset, bool is_ego) {
  AdamOptions options;
  if (dataset == scene::DatasetId::kArgoverse2) {
    options.learning_rate = 1e-3;
    options.epochs = is_ego ? 200 : 150;
  } else {
    options.learning_rate = is_ego ? 1e-3 : 5e-3;
    options.epochs = is_ego ? 150 : 100;
  }
  return options;
}

absl::StatusOr<Type2Parameters> InitialType2Parameters(
    std::span<const PreparedTrajectory> trajectories, int degree, NoiseModelKind kind) {
  if (trajectories.empty()) return absl::InvalidArgumentError("no trajectories to analyse");
  Eigen::MatrixXd second_moment = Eigen::MatrixXd::Zero(2 * degree, 2 * degree);
  double squared_residuals = 0.0;
  double residual_dof = 0.0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const PreparedTrajectory& trajectory = trajectories[i];
    const int samples = static_cast<int>(trajectory.offsets.cols()) - 1;
    if (trajectory.kind != kind || trajectory.basis.rows() != degree + 1) {
      return absl::InvalidArgumentError(
          absl::StrCat("trajectory ", i, " was prepared for another degree or noise model"));
    }
    if (samples < degree) {
      return absl::InvalidArgumentError(absl::StrCat("trajectory ", i, " has ", samples + 1,
                                                     " samples; degree ", degree, " needs ",
                                                     degree + 1));
    }
    const auto phi = trajectory.basis.topRows(degree).rightCols(samples);
    Eigen::MatrixXd normal = phi * phi.transpose();
    normal.diagonal().array() += 1e-9;
    const Eigen::LDLT<Eigen::MatrixXd> solver(normal);
    Eigen::VectorXd omega(2 * degree);
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::VectorXd target = trajectory.offsets.row(axis).tail(samples).transpose();
      const Eigen::VectorXd coefficients = solver.solve(phi * target);
      omega.segment(axis * degree, degree) = coefficients;
      squared_residuals += (target - phi.transpose() * coefficients).squaredNorm();
    }
    residual_dof += 2.0 * std::max(samples - degree, 1);
    second_moment += omega * omega.transpose();
  }
  second_moment /= static_cast<double>(trajectories.size());
  second_moment.diagonal().array() += 1e-6;
  const double variance = std::max(squared_residuals / residual_dof, 1e-10);
  const double sigma = std::sqrt(variance);
  poly::EgoNoise ego{sigma, 0.0};
  poly::PolarNoise polar{sigma / (20.0 * std::sqrt(2.0)), variance / 4.0, variance / 80.0,
                         variance / 3200.0, std::sqrt(variance / 2.0)};
  return EncodeType2Parameters(degree, kind, second_moment, ego, polar);
}

absl::StatusOr<EmpiricalBayesEstimate> EstimateEmpiricalBayes(
    std::span<const PreparedTrajectory> trajectories, int degree, NoiseModelKind kind,
    const AdamOptions& options, const std::function<void(int, int)>& progress) {
  if (options.batch_size < 1 || options.epochs < 0 || !(options.learning_rate > 0)) {
    return absl::InvalidArgumentError("Adam options need batch_size >= 1, epochs >= 0, lr > 0");
  }
  TRAJBENCH_ASSIGN_OR_RETURN(Type2Parameters parameters,
                             InitialType2Parameters(trajectories, degree, kind));
  const int count = static_cast<int>(trajectories.size());
  const int batch_size = std::min(options.batch_size, count);
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(options.seed);
  const Eigen::Index size = parameters.values.size();
  Eigen::VectorXd first_moment = Eigen::VectorXd::Zero(size);
  Eigen::VectorXd second_moment = Eigen::VectorXd::Zero(size);
  long long step = 0;
  std::vector<double> epoch_mean_log_likelihood;
  epoch_mean_log_likelihood.reserve(options.epochs);
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    std::shuffle(order.begin(), order.end(), rng);
    double epoch_log_likelihood = 0.0;
    for (int begin = 0; begin < count; begin += batch_size) {
      const int end = std::min(begin + batch_size, count);
      Type2Model model(parameters);
      bool finite = true;
      for (int k = begin; k < end; ++k) {
        const double log_likelihood = model.LogLikelihood(trajectories[order[k]], true);
        finite = finite && std::isfinite(log_likelihood);
        epoch_log_likelihood += log_likelihood;
      }
      const Eigen::VectorXd gradient = model.TakeGradient(1.0 / (end - begin));
      if (!finite || !gradient.allFinite()) {
        return absl::InternalError(absl::StrCat("type-II likelihood became non-finite in epoch ",
                                                epoch, " (degree ", degree, ")"));
      }
      ++step;
      first_moment = options.beta1 * first_moment + (1.0 - options.beta1) * gradient;
      second_moment = options.beta2 * second_moment + (1.0 - options.beta2) * gradient.cwiseAbs2();
      const double first_correction = 1.0 - std::pow(options.beta1, static_cast<double>(step));
      const double second_correction = 1.0 - std::pow(options.beta2, static_cast<double>(step));
      // Ascent: the objective is maximised.
      parameters.values.array() +=
          options.learning_rate * (first_moment.array() / first_correction) /
          ((second_moment.array() / second_correction).sqrt() + options.epsilon);
    }
    epoch_mean_log_likelihood.push_back(epoch_log_likelihood / count);
    if (progress) progress(epoch + 1, options.epochs);
  }
  EmpiricalBayesEstimate estimate;
  estimate.parameters = parameters;
  estimate.trajectories = count;
  estimate.epoch_mean_log_likelihood = std::move(epoch_mean_log_likelihood);
  Type2Model model(parameters);
  double steps = 0.0;
  for (const PreparedTrajectory& trajectory : trajectories) {
    estimate.log_likelihood += model.LogLikelihood(trajectory, false);
    steps += static_cast<double>(trajectory.offsets.cols());
  }
  estimate.mean_steps = steps / count;
  return estimate;
}

}  // namespace trajbench::analysis
