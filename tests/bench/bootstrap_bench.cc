// Bootstrap intervals at full-benchmark size: 44,000 scenes x 20 metric keys x 1,000 replicates
// (about the WO validation split). Repeated 5 times; the median is the figure to read.
#include <benchmark/benchmark.h>

#include <string>

#include "absl/strings/str_cat.h"
#include "server/metrics/stats/bootstrap.h"
#include "server/metrics/stats/metric_accumulator.h"
#include "server/metrics/stats/seeded_random.h"

namespace trajbench::metrics {
namespace {

constexpr int kScenes = 44000;
constexpr int kKeys = 20;

MetricAccumulator MakeResults() {
  Xoshiro256StarStar random(1);
  MetricAccumulator accumulator;
  for (int scene = 0; scene < kScenes; ++scene) {
    SceneMetrics row;
    row.scene_id = absl::StrCat("scene_", scene);
    for (int key = 0; key < kKeys; ++key) {
      const double value = static_cast<double>(random.UniformBelow(1000)) / 100.0;
      if (key % 2 == 0) {
        row.Set(absl::StrCat("metric_", key), value);
      } else {
        row.SetRatio(absl::StrCat("rate_", key), random.UniformBelow(4), 1.0 + key % 5);
      }
    }
    if (!accumulator.Add(row).ok()) return {};
  }
  return accumulator;
}

void BM_BootstrapIntervals(benchmark::State& state) {
  const MetricAccumulator accumulator = MakeResults();
  BootstrapOptions options;
  options.replicates = 1000;
  options.seed = 3;
  for (auto _ : state) {
    auto intervals = BootstrapIntervals(accumulator, options);
    if (!intervals.ok()) {
      state.SkipWithError(intervals.status().ToString().c_str());
      break;
    }
    benchmark::DoNotOptimize(intervals);
  }
  state.counters["scenes"] = kScenes;
  state.counters["keys"] = kKeys;
  state.counters["replicates"] = options.replicates;
}
BENCHMARK(BM_BootstrapIntervals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace trajbench::metrics
