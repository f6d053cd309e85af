// Import throughput: read + homogenize + polynomial fits + cache encoding, per scene on one core,
// for synthetic WO-domain scenes of the size of real WO scenes (the corpus keeps generated scenes
// with at least kMinAgents tracks and kMinMapFeatures map features; the counters report the
// averages). The per-stage benchmarks show where the time goes; BM_ImportPipelineWo runs the
// whole `trajbench import` pipeline (shard in, cache file out) on one thread.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "clients/cli/import_pipeline.h"
#include "datasets/cache/scene_record.h"
#include "datasets/homogenize/homogenizer.h"
#include "datasets/synthetic/scene_generator.h"
#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/scenario_file.h"
#include "waymo/scenario.pb.h"

namespace trajbench {
namespace {

constexpr int kScenes = 16;
constexpr int kCandidates = 400;
constexpr size_t kMinAgents = 75;
constexpr size_t kMinMapFeatures = 250;

struct WoCorpus {
  std::vector<std::string> records;
  std::vector<scene::RawScene> raw;
  std::vector<int64_t> indices;  // generator indices of the kept scenes
  double agents = 0.0;
  double map_features = 0.0;
};

size_t MapFeatures(const scene::RawMap& map) {
  return map.lanes.size() + map.road_lines.size() + map.road_edges.size() + map.crosswalks.size() +
         map.stop_signs.size() + map.speed_bumps.size() + map.driveways.size();
}

WoCorpus BuildCorpus() {
  WoCorpus corpus;
  synthetic::SyntheticOptions options;
  options.domain = synthetic::Domain::kWo;
  options.seed = 11;
  for (int i = 0; i < kCandidates && static_cast<int>(corpus.raw.size()) < kScenes; ++i) {
    absl::StatusOr<scene::RawScene> raw = synthetic::GenerateScene(options, i);
    if (!raw.ok() || raw->tracks.size() < kMinAgents || MapFeatures(raw->map) < kMinMapFeatures) {
      continue;
    }
    corpus.records.push_back(waymo::ScenarioFromRawScene(*raw).SerializeAsString());
    corpus.raw.push_back(std::move(*raw));
    corpus.indices.push_back(i);
  }
  for (const scene::RawScene& raw : corpus.raw) {
    corpus.agents += static_cast<double>(raw.tracks.size()) / corpus.raw.size();
    corpus.map_features += static_cast<double>(MapFeatures(raw.map)) / corpus.raw.size();
  }
  return corpus;
}

const WoCorpus& Corpus() {
  static const WoCorpus corpus = BuildCorpus();
  return corpus;
}

// False (and the benchmark skipped) when no generated scene had the wanted size.
bool HaveCorpus(benchmark::State& state) {
  if (!Corpus().raw.empty()) return true;
  state.SkipWithError("no generated WO scene has the wanted size");
  return false;
}

void SetSceneCounters(benchmark::State& state, int64_t scenes) {
  state.SetItemsProcessed(scenes);
  state.counters["agents"] = Corpus().agents;
  state.counters["map_features"] = Corpus().map_features;
}

homogenize::HomogenizeOptions Options(homogenize::Task task) {
  homogenize::HomogenizeOptions options;
  options.task = task;
  options.horizon_steps = 41;
  return options;
}

// Proto parse + conversion to RawScene.
void BM_ReadWoScene(benchmark::State& state) {
  if (!HaveCorpus(state)) return;
  const WoCorpus& corpus = Corpus();
  int64_t done = 0;
  for (auto _ : state) {
    waymo::Scenario scenario;
    scenario.ParseFromString(corpus.records[done % corpus.records.size()]);
    absl::StatusOr<scene::RawScene> raw = waymo::RawSceneFromScenario(scenario);
    benchmark::DoNotOptimize(raw);
    ++done;
  }
  SetSceneCounters(state, done);
}
BENCHMARK(BM_ReadWoScene)->Unit(benchmark::kMillisecond);

// Homogenization with the history tracker and the TLS map fits.
void BM_HomogenizeWoScene(benchmark::State& state) {
  if (!HaveCorpus(state)) return;
  const WoCorpus& corpus = Corpus();
  const homogenize::HomogenizeOptions options = Options(homogenize::Task::kSimAgents);
  int64_t done = 0;
  for (auto _ : state) {
    absl::StatusOr<homogenize::HomogenizeOutcome> outcome =
        homogenize::Homogenize(corpus.raw[done % corpus.raw.size()], options);
    benchmark::DoNotOptimize(outcome);
    ++done;
  }
  SetSceneCounters(state, done);
}
BENCHMARK(BM_HomogenizeWoScene)->Unit(benchmark::kMillisecond);

// Read + homogenize + cache encoding of one scene: the per-scene work of `import`.
void BM_ImportWoScene(benchmark::State& state) {
  if (!HaveCorpus(state)) return;
  const WoCorpus& corpus = Corpus();
  const homogenize::HomogenizeOptions options = Options(homogenize::Task::kSimAgents);
  int64_t done = 0;
  int64_t kept = 0;
  size_t bytes = 0;
  for (auto _ : state) {
    waymo::Scenario scenario;
    scenario.ParseFromString(corpus.records[done % corpus.records.size()]);
    absl::StatusOr<scene::RawScene> raw = waymo::RawSceneFromScenario(scenario);
    if (!raw.ok()) {
      state.SkipWithError("conversion failed");
      return;
    }
    absl::StatusOr<homogenize::HomogenizeOutcome> outcome = homogenize::Homogenize(*raw, options);
    if (!outcome.ok()) {
      state.SkipWithError("homogenization failed");
      return;
    }
    if (outcome->scene) {
      bytes += cache::EncodeScene(*outcome->scene).size();
      ++kept;
    }
    ++done;
  }
  SetSceneCounters(state, done);
  state.counters["cache_record_bytes"] = kept > 0 ? static_cast<double>(bytes) / kept : 0.0;
}
BENCHMARK(BM_ImportWoScene)->Unit(benchmark::kMillisecond);

// The whole pipeline of `trajbench import --threads 1` over one shard: file reading, CRC checks,
// homogenization, cache writing.
void BM_ImportPipelineWo(benchmark::State& state) {
  if (!HaveCorpus(state)) return;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("trajbench_import_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  if (!waymo::WriteWoScenarioFile(Corpus().raw, (dir / "corpus.tfrecord").string()).ok()) {
    state.SkipWithError("could not write the corpus shard");
    return;
  }
  cli::ImportOptions options;
  options.dataset = scene::DatasetId::kWaymo;
  options.raw_paths = {(dir / "corpus.tfrecord").string()};
  options.homogenize = Options(homogenize::Task::kSimAgents);
  options.out = (dir / "wo.cache").string();
  int64_t done = 0;
  for (auto _ : state) {
    absl::StatusOr<cli::ImportSummary> summary = cli::RunImport(options);
    if (!summary.ok()) {
      state.SkipWithError("import failed");
      break;
    }
    done += summary->report.scenes_in;
  }
  SetSceneCounters(state, done);
  state.counters["cache_file_bytes_per_scene"] =
      static_cast<double>(std::filesystem::file_size(options.out)) / Corpus().raw.size();
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ImportPipelineWo)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench
