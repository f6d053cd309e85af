// Scene cache throughput on WO-sized scenes (tests/unit/cache/wo_like_scene.h: 80 agents, 300
// map elements): encoding and decoding one record, writing a cache file and reading it back in
// full or input-only. Reports bytes/s of the encoded records and scenes/s.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "datasets/cache/scene_cache_reader.h"
#include "datasets/cache/scene_cache_writer.h"
#include "datasets/cache/scene_record.h"
#include "tests/unit/cache/wo_like_scene.h"

namespace trajbench::cache {
namespace {

constexpr int kScenes = 16;

const std::vector<scene::Scene>& Scenes() {
  static const std::vector<scene::Scene>* const scenes = [] {
    auto* list = new std::vector<scene::Scene>;
    for (int i = 0; i < kScenes; ++i) {
      list->push_back(testing::WoLikeScene(100 + i, "bench-" + std::to_string(i)));
    }
    return list;
  }();
  return *scenes;
}

// One file per process, so that concurrent runs do not share it.
std::string BenchPath() {
  return "/tmp/trajbench_cache_bench_" + std::to_string(::getpid()) + ".tbc";
}

void SetCounters(benchmark::State& state, int64_t bytes_per_iteration, int scenes_per_iteration) {
  state.SetBytesProcessed(state.iterations() * bytes_per_iteration);
  state.SetItemsProcessed(state.iterations() * scenes_per_iteration);
  state.counters["scenes/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * scenes_per_iteration), benchmark::Counter::kIsRate);
}

void BM_EncodeScene(benchmark::State& state) {
  const scene::Scene& scene = Scenes().front();
  int64_t bytes = 0;
  for (auto _ : state) {
    const std::string record = EncodeScene(scene);
    bytes = static_cast<int64_t>(record.size());
    benchmark::DoNotOptimize(record.data());
  }
  state.counters["record_bytes"] = static_cast<double>(bytes);
  SetCounters(state, bytes, 1);
}
BENCHMARK(BM_EncodeScene);

void BM_DecodeScene(benchmark::State& state) {
  const std::string record = EncodeScene(Scenes().front());
  for (auto _ : state) {
    absl::StatusOr<scene::Scene> scene = DecodeScene(record, "bench");
    if (!scene.ok()) state.SkipWithError(std::string(scene.status().message()).c_str());
    benchmark::DoNotOptimize(scene);
  }
  SetCounters(state, static_cast<int64_t>(record.size()), 1);
}
BENCHMARK(BM_DecodeScene);

int64_t WriteBenchCache() {
  CacheHeader header;
  header.protocol = "trajbench-homogenize-1";
  header.task = "sim-agents";
  header.source = scene::DatasetId::kWaymo;
  header.split = "bench";
  absl::StatusOr<std::unique_ptr<SceneCacheWriter>> writer =
      SceneCacheWriter::Create(BenchPath(), header);
  if (!writer.ok()) return -1;
  for (const scene::Scene& scene : Scenes()) {
    if (!(*writer)->Append(scene).ok()) return -1;
  }
  if (!(*writer)->Finish().ok()) return -1;
  std::FILE* file = std::fopen(BenchPath().c_str(), "rb");
  if (file == nullptr) return -1;
  std::fseek(file, 0, SEEK_END);
  const int64_t size = std::ftell(file);
  std::fclose(file);
  return size;
}

void BM_WriteCache(benchmark::State& state) {
  int64_t size = 0;
  for (auto _ : state) {
    size = WriteBenchCache();
    if (size < 0) state.SkipWithError("writing the cache failed");
  }
  SetCounters(state, size, kScenes);
  std::remove(BenchPath().c_str());
}
BENCHMARK(BM_WriteCache)->Unit(benchmark::kMillisecond);

void ReadCache(benchmark::State& state, bool input_only) {
  const int64_t size = WriteBenchCache();
  absl::StatusOr<std::unique_ptr<SceneCacheReader>> reader = SceneCacheReader::Open(BenchPath());
  if (size < 0 || !reader.ok()) {
    state.SkipWithError("preparing the cache failed");
    return;
  }
  for (auto _ : state) {
    for (int64_t i = 0; i < (*reader)->size(); ++i) {
      if (input_only) {
        absl::StatusOr<scene::SceneInput> input = (*reader)->ReadInput(i);
        if (!input.ok()) state.SkipWithError("reading an input failed");
        benchmark::DoNotOptimize(input);
      } else {
        absl::StatusOr<scene::Scene> scene = (*reader)->Read(i);
        if (!scene.ok()) state.SkipWithError("reading a scene failed");
        benchmark::DoNotOptimize(scene);
      }
    }
  }
  SetCounters(state, size, kScenes);
  std::remove(BenchPath().c_str());
}

void BM_ReadCache(benchmark::State& state) { ReadCache(state, false); }
BENCHMARK(BM_ReadCache)->Unit(benchmark::kMillisecond);

void BM_ReadCacheInputOnly(benchmark::State& state) { ReadCache(state, true); }
BENCHMARK(BM_ReadCacheInputOnly)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench::cache
