// Maximum type-II likelihood estimation of the prior and the observation noise (thesis 3.4,
// eq. "prior_optimization") by Adam in shuffled mini-batches, maximising the mean log-likelihood
// of a batch. Defaults are the thesis' hyper-parameter table (batch 1024, lr 1e-3;
// ThesisAdamOptions gives the per-dataset epochs and rates).
//
// Start point (ours; the thesis does not say): least-squares fits with the first control point
// fixed give the empirical covariance of omega (plus 1e-6 m^2 on the diagonal) and the residual
// variance s^2 per coordinate; the ego model starts at sigma_diag = s, sigma_cov = 0, the polar
// model at sigma_c^2 = s^2 / 2, b0 = s^2 / 4, b1 = s^2 / 80 m, b2 = s^2 / 3200 m^2,
// sigma_psi = s / (20 sqrt 2) rad (each term a fraction of s^2 at 20 m).
#ifndef TRAJBENCH_DATASETS_ANALYSIS_EMPIRICAL_BAYES_H_
#define TRAJBENCH_DATASETS_ANALYSIS_EMPIRICAL_BAYES_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/analysis/type2_likelihood.h"
#include "datasets/analysis/type2_parameters.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::analysis {

struct AdamOptions {
  double learning_rate = 1e-3;
  int epochs = 150;
  int batch_size = 1024;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
  uint64_t seed = 1;  // mini-batch shuffling
};

// Thesis table "Hyper-parameters of the empirical Bayes method": A2 lr 1e-3, epochs 200 (ego) /
// 150 (non-ego); WO lr 1e-3 / 5e-3, epochs 150 / 100; batch 1024.
AdamOptions ThesisAdamOptions(scene::DatasetId dataset, bool is_ego);

struct EmpiricalBayesEstimate {
  Type2Parameters parameters;
  double log_likelihood = 0.0;  // summed over all trajectories at the estimate
  int trajectories = 0;
  double mean_steps = 0.0;  // T of the BIC
  // Per epoch, the mean log-likelihood per trajectory over its mini-batches (each batch at the
  // parameters before its step): a flat tail shows convergence.
  std::vector<double> epoch_mean_log_likelihood;
};

// The least-squares start point described above. InvalidArgument when a trajectory has fewer
// samples after the first than the degree, or the set is empty or mixes kinds.
absl::StatusOr<Type2Parameters> InitialType2Parameters(
    std::span<const PreparedTrajectory> trajectories, int degree, NoiseModelKind kind);

// progress(epoch, epochs) after each epoch (may be empty).
absl::StatusOr<EmpiricalBayesEstimate> EstimateEmpiricalBayes(
    std::span<const PreparedTrajectory> trajectories, int degree, NoiseModelKind kind,
    const AdamOptions& options, const std::function<void(int, int)>& progress = {});

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_EMPIRICAL_BAYES_H_
