// Marginal scoring of one scene: a target with a 60-step (6 s) future and a 6-mode prediction,
// the A2 single-agent case. Two paths: ScoreMarginal (the SceneMetrics with its std::map entries
// and the two per-step curves) and ComputeMarginalScores (the allocation-light scalar struct).
// Throughput is reported as scenes per second (items_per_second).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "server/metrics/marginal/joint_metrics.h"
#include "server/metrics/marginal/marginal_metrics.h"

namespace trajbench::metrics {
namespace {

constexpr int kFutureSteps = 60;
constexpr int kModes = 6;
constexpr int kAgents = 8;

// A scene of kAgents agents whose truth drives along a gentle curve, and a prediction of the
// target (agent 0) whose modes fan out around it; fixed seed.
struct Fixture {
  scene::Scene scene;
  Prediction prediction;

  explicit Fixture(int predicted_agents) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3);
    scene.input.scene_id = "bench";
    scene.input.num_history_steps = 1;
    scene.truth.num_future_steps = kFutureSteps;
    for (int a = 0; a < kAgents; ++a) {
      scene::AgentHistory history;
      history.id = a;
      history.positions = scene::StepPoints::Zero(1, 2);
      history.velocities = scene::StepPoints::Zero(1, 2);
      history.headings = Eigen::VectorXd::Zero(1);
      history.valid = scene::StepMask::Constant(1, true);
      scene.input.agents.push_back(history);
      scene::AgentFuture future;
      future.positions.resize(kFutureSteps, 2);
      for (int t = 0; t < kFutureSteps; ++t) {
        const double s = 1.0 * (t + 1);
        future.positions.row(t) << 10.0 * a + s, 0.002 * s * s;
      }
      future.velocities = scene::StepPoints::Zero(kFutureSteps, 2);
      future.headings = Eigen::VectorXd::Zero(kFutureSteps);
      future.valid = scene::StepMask::Constant(kFutureSteps, true);
      future.length = 4.8;
      future.width = 2.0;
      future.height = 1.0;
      scene.truth.agents.push_back(future);
    }
    scene.input.target_agents = {0};
    for (int a = 0; a < predicted_agents; ++a) scene.truth.evaluated_agents.push_back(a);
    for (int a = 0; a < predicted_agents; ++a) prediction.agents.push_back(a);
    prediction.num_modes = kModes;
    prediction.num_steps = kFutureSteps;
    prediction.probabilities = {0.3, 0.25, 0.2, 0.1, 0.1, 0.05};
    prediction.values.resize(prediction.Index(kModes, 0, 0));
    for (int m = 0; m < kModes; ++m) {
      for (int a = 0; a < predicted_agents; ++a) {
        for (int t = 0; t < kFutureSteps; ++t) {
          const size_t base = prediction.Index(m, a, t);
          prediction.values[base] = scene.truth.agents[a].positions(t, 0) + noise(rng);
          prediction.values[base + 1] =
              scene.truth.agents[a].positions(t, 1) + 0.02 * (m - 2.5) * t + noise(rng);
          prediction.values[base + 2] = 0.0;
        }
      }
    }
  }
};

void BM_ScoreMarginal(benchmark::State& state) {
  const Fixture fixture(1);
  for (auto _ : state) {
    absl::StatusOr<SceneMetrics> metrics = ScoreMarginal(fixture.scene, fixture.prediction);
    benchmark::DoNotOptimize(metrics);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScoreMarginal);

void BM_ComputeMarginalScores(benchmark::State& state) {
  const Fixture fixture(1);
  for (auto _ : state) {
    absl::StatusOr<MarginalScores> scores =
        ComputeMarginalScores(fixture.scene, fixture.prediction);
    benchmark::DoNotOptimize(scores);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ComputeMarginalScores);

// The joint scorer on 8 evaluated agents x 6 scene modes x 60 steps (no road edges).
void BM_ScoreJoint(benchmark::State& state) {
  const Fixture fixture(kAgents);
  for (auto _ : state) {
    absl::StatusOr<SceneMetrics> metrics = ScoreJoint(fixture.scene, fixture.prediction);
    benchmark::DoNotOptimize(metrics);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ScoreJoint);

}  // namespace
}  // namespace trajbench::metrics
