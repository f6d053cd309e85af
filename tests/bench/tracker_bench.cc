// Control-point tracking of one scene: 50 agents x 50 history steps at 10 Hz (the homogenized
// history), each agent with its own geometry-dependent non-ego noise.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "datasets/poly/control_point_tracker.h"
#include "datasets/poly/tracking_noise.h"

namespace trajbench::poly {
namespace {

constexpr int kAgents = 50;
constexpr int kSteps = 50;

std::vector<std::vector<TrackerObservation>> MakeScene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> speed(0.0, 15.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> yaw_rate(-0.2, 0.2);
  std::uniform_real_distribution<double> place(-60.0, 60.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  const TrackingNoiseModel model =
      TrackingNoiseModel::ForAgent(scene::DatasetId::kWaymo, scene::AgentType::kVehicle, false);
  std::vector<std::vector<TrackerObservation>> agents(kAgents);
  for (auto& observations : agents) {
    const double v = speed(rng);
    const double w = yaw_rate(rng);
    double heading = angle(rng);
    Eigen::Vector2d position(place(rng), place(rng));
    for (int step = 0; step < kSteps; ++step) {
      TrackerObservation o;
      o.time = 0.1 * step;
      o.valid = step % 17 != 5;  // an occasional dropout
      o.velocity = v * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      o.position = position + Eigen::Vector2d(noise(rng), noise(rng));
      o.covariance =
          model.Covariance(o.position, heading, Eigen::Vector2d::Zero(), 0.0, step == kSteps - 1);
      observations.push_back(o);
      position += 0.1 * o.velocity;
      heading += 0.1 * w;
    }
  }
  return agents;
}

void BM_TrackScene50x50(benchmark::State& state) {
  const auto scene = MakeScene(7);
  const ControlPointTrackerOptions options;
  for (auto _ : state) {
    for (const auto& observations : scene) {
      absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, options);
      benchmark::DoNotOptimize(tracked);
    }
  }
  state.SetItemsProcessed(state.iterations() * kAgents * kSteps);
  state.SetLabel("one scene = 50 agents x 50 steps");
}
BENCHMARK(BM_TrackScene50x50)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench::poly
