// Throughput of the type-II likelihood with its analytic gradient (datasets/analysis), one core:
// trajectories per second for 5-s, 10 Hz trajectories (51 samples) at degree 5, ego and polar
// noise models. The target scale for the real datasets is 100,000 trajectories per second.
#include <benchmark/benchmark.h>

#include <vector>

#include "datasets/analysis/trajectory_sampler.h"
#include "datasets/analysis/type2_likelihood.h"
#include "datasets/analysis/type2_parameters.h"
#include "datasets/poly/trajectory_prior.h"

namespace trajbench::analysis {
namespace {

constexpr int kTrajectories = 1024;

Eigen::MatrixXd AxisOrderPrior(int degree) {
  const Eigen::MatrixXd interleaved = poly::KinematicTrajectoryPrior(degree, 5.0);
  Eigen::MatrixXd axis(2 * degree, 2 * degree);
  for (int i = 0; i < 2 * degree; ++i) {
    for (int j = 0; j < 2 * degree; ++j) {
      axis((i % 2) * degree + i / 2, (j % 2) * degree + j / 2) = interleaved(i, j);
    }
  }
  return axis;
}

void BM_Type2LikelihoodAndGradient(benchmark::State& state) {
  const auto kind = static_cast<NoiseModelKind>(state.range(0));
  const int degree = static_cast<int>(state.range(1));
  TrajectorySamplerOptions options;
  options.degree = degree;
  options.prior_covariance_axis_order = AxisOrderPrior(degree);
  options.kind = kind;
  options.ego = {0.02, 0.0};
  options.polar = {1e-3, 1e-3, 1e-4, 1e-5, 0.04};
  std::vector<PreparedTrajectory> prepared;
  for (const AnalysisTrajectory& trajectory : SampleTrajectories(options, kTrajectories)) {
    prepared.push_back(*PrepareTrajectory(trajectory, degree, kind));
  }
  const Type2Parameters parameters = EncodeType2Parameters(
      degree, kind, options.prior_covariance_axis_order, options.ego, options.polar);
  for (auto _ : state) {
    Type2Model model(parameters);
    double total = 0.0;
    for (const PreparedTrajectory& trajectory : prepared) {
      total += model.LogLikelihood(trajectory, true);
    }
    benchmark::DoNotOptimize(total);
    benchmark::DoNotOptimize(model.TakeGradient(1.0));
  }
  state.SetItemsProcessed(state.iterations() * kTrajectories);
}
BENCHMARK(BM_Type2LikelihoodAndGradient)
    ->Args({static_cast<int>(NoiseModelKind::kEgo), 5})
    ->Args({static_cast<int>(NoiseModelKind::kPolar), 5})
    ->Args({static_cast<int>(NoiseModelKind::kPolar), 8})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench::analysis
