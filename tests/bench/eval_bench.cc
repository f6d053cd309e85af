// Evaluation throughput: `trajbench eval` without the command line — the constant_velocity
// baseline over a synthetic WO marginal cache (100 scenes, 41 future steps, the cross-dataset
// protocol), every scene read from the cache, predicted, post-processed and scored, then
// aggregated with bootstrap intervals. Arguments: runner threads (= plugin instances) and the
// isolation (0 in-process, 1 sandboxed worker processes). Reports scenes/s over wall time.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "clients/cli/import_pipeline.h"
#include "datasets/synthetic/dataset_writer.h"
#include "server/eval/evaluator.h"
#include "server/plugin_host/plugin_host.h"

namespace trajbench {
namespace {

constexpr int kScenes = 100;

// The cache, written once per process (empty when making it failed; the error is kept).
struct BenchCache {
  std::string path;
  std::string error;
};

const BenchCache& Cache() {
  static const BenchCache* const cache = [] {
    auto* made = new BenchCache;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("trajbench_eval_bench_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    synthetic::SyntheticOptions synth;
    synth.domain = synthetic::Domain::kWo;
    synth.seed = 3;
    absl::Status written = synthetic::WriteSyntheticDataset(synth, kScenes, (dir / "raw").string());
    if (!written.ok()) {
      made->error = std::string(written.message());
      return made;
    }
    cli::ImportOptions import;
    import.dataset = scene::DatasetId::kWaymo;
    import.raw_paths = {(dir / "raw").string()};
    import.homogenize.task = homogenize::Task::kMarginal;
    import.homogenize.horizon_steps = 41;
    import.threads = 2;
    import.out = (dir / "wo_val_marginal.cache").string();
    absl::StatusOr<cli::ImportSummary> imported = cli::RunImport(import);
    if (!imported.ok()) {
      made->error = std::string(imported.status().message());
      return made;
    }
    made->path = import.out;
    return made;
  }();
  return *cache;
}

void BM_EvalConstantVelocity(benchmark::State& state) {
  const BenchCache& cache = Cache();
  if (cache.path.empty()) {
    state.SkipWithError(cache.error.c_str());
    return;
  }
  const int threads = static_cast<int>(state.range(0));
  plugin_host::PluginHostOptions host;
  host.library_path = TRAJBENCH_CONSTANT_VELOCITY_PLUGIN_PATH;
  host.worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  host.isolation =
      state.range(1) == 0 ? plugin_host::Isolation::kInProcess : plugin_host::Isolation::kProcess;
  host.instances = threads;
  absl::StatusOr<std::unique_ptr<predictor::Predictor>> predictor = plugin_host::OpenPlugin(host);
  if (!predictor.ok()) {
    state.SkipWithError(std::string(predictor.status().message()).c_str());
    return;
  }
  eval::EvalOptions options;
  options.threads = threads;
  int64_t scenes = 0;
  for (auto _ : state) {
    absl::StatusOr<eval::EvalResult> result = eval::Evaluate(cache.path, **predictor, options);
    if (!result.ok()) {
      state.SkipWithError(std::string(result.status().message()).c_str());
      return;
    }
    scenes = result->scenes;
    benchmark::DoNotOptimize(result->metrics);
  }
  state.counters["scenes"] = static_cast<double>(scenes);
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations() * scenes),
                                                  benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EvalConstantVelocity)
    ->ArgNames({"threads", "process"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace trajbench
