// Total-least-squares map fitting per scene: one benchmark iteration fits the 200 lane centre
// lines of a synthetic scene (40 points each), the load that the per-scene budget of the issue
// (tracking + map fit under 5 ms on one core) assumes.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "datasets/poly/lane_fit.h"
#include "datasets/poly/tls_fit.h"

namespace trajbench::poly {
namespace {

constexpr int kLanesPerScene = 200;
constexpr int kPointsPerLane = 40;

// Mildly curved lanes: clothoid-like centre lines starting with curvature |k| <= 0.02 / m (radius
// >= 50 m) that changes by at most 4e-4 / m^2, 20..80 m long, point spacing varying by +-30 %
// around the mean (map polylines are not evenly sampled), anywhere in a 1 km square.
// Deterministic for a given seed.
std::vector<MapElementPoints> MakeScene(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-500.0, 500.0);
  std::uniform_real_distribution<double> heading(-3.14159, 3.14159);
  std::uniform_real_distribution<double> curvature(-0.02, 0.02);
  std::uniform_real_distribution<double> curvature_rate(-4e-4, 4e-4);
  std::uniform_real_distribution<double> length(20.0, 80.0);
  std::uniform_real_distribution<double> spacing_factor(0.7, 1.3);
  std::vector<MapElementPoints> lanes;
  lanes.reserve(kLanesPerScene);
  for (int lane = 0; lane < kLanesPerScene; ++lane) {
    const double mean_spacing = length(rng) / (kPointsPerLane - 1);
    double x = position(rng);
    double y = position(rng);
    double theta = heading(rng);
    double kappa = curvature(rng);
    const double kappa_rate = curvature_rate(rng);
    MapElementPoints points(kPointsPerLane, 2);
    points.row(0) << x, y;
    for (int l = 1; l < kPointsPerLane; ++l) {
      const double ds = mean_spacing * spacing_factor(rng);
      // Exact for a circular arc of the mid-step curvature.
      const double turn = (kappa + 0.5 * kappa_rate * ds) * ds;
      x += ds * std::cos(theta + 0.5 * turn);
      y += ds * std::sin(theta + 0.5 * turn);
      theta += turn;
      kappa += kappa_rate * ds;
      points.row(l) << x, y;
    }
    lanes.push_back(std::move(points));
  }
  return lanes;
}

void FitScene(benchmark::State& state, const TlsFitOptions& options) {
  const std::vector<MapElementPoints> lanes = MakeScene(7);
  long updates = 0;
  for (auto _ : state) {
    for (const MapElementPoints& lane : lanes) {
      absl::StatusOr<TlsFitResult> fit = FitTotalLeastSquares(lane, options);
      if (!fit.ok()) {
        state.SkipWithError("fit failed");
        return;
      }
      updates += fit->iterations;
      benchmark::DoNotOptimize(fit->curve);
    }
  }
  state.counters["updates_per_lane"] = benchmark::Counter(
      static_cast<double>(updates) / kLanesPerScene, benchmark::Counter::kAvgIterations);
}

// The thesis settings: <= 3 updates or eps < 1e-5 m^2.
void BM_TlsFitScene(benchmark::State& state) { FitScene(state, TlsFitOptions()); }
BENCHMARK(BM_TlsFitScene)->Unit(benchmark::kMillisecond);

// Worst case of the same budget: the tolerance never stops early, every lane takes 3 updates
// (or stops when no step decreases eps).
void BM_TlsFitSceneNoTolerance(benchmark::State& state) {
  TlsFitOptions options;
  options.residual_tolerance = 0.0;
  FitScene(state, options);
}
BENCHMARK(BM_TlsFitSceneNoTolerance)->Unit(benchmark::kMillisecond);

// The chord-length least-squares starting point alone, for comparison.
void BM_ChordLengthFitScene(benchmark::State& state) {
  TlsFitOptions options;
  options.max_iterations = 0;
  FitScene(state, options);
}
BENCHMARK(BM_ChordLengthFitScene)->Unit(benchmark::kMillisecond);

// The piecewise lane fit (splitting while the AFE is >= 0.1 m) on the same scene.
void BM_LanePiecewiseFitScene(benchmark::State& state) {
  const std::vector<MapElementPoints> lanes = MakeScene(7);
  long pieces = 0;
  for (auto _ : state) {
    for (const MapElementPoints& lane : lanes) {
      absl::StatusOr<std::vector<LanePiece>> fit = FitLanePiecewise(lane);
      if (!fit.ok()) {
        state.SkipWithError("fit failed");
        return;
      }
      pieces += static_cast<long>(fit->size());
      benchmark::DoNotOptimize(fit->data());
    }
  }
  state.counters["pieces_per_lane"] = benchmark::Counter(
      static_cast<double>(pieces) / kLanesPerScene, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_LanePiecewiseFitScene)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench::poly
