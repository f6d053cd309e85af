// Whole-file Parquet decoding from memory (ParseParquet): the real A2 scenario file (fastparquet,
// SNAPPY, PLAIN) and the corpus' dictionary-encoded file (arrow-rs, SNAPPY, RLE_DICTIONARY).
// Throughput counts the uncompressed bytes of the column chunks (the sum of their
// total_uncompressed_size), so codecs and encodings compare on the same footing. A missing file
// makes the benchmark report an error instead of a figure.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>
#include <vector>

#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/parquet_footer.h"
#include "datasets/argoverse2/parquet_table.h"

namespace trajbench::argoverse2 {
namespace {

constexpr char kRealA2[] =
    "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151/"
    "scenario_0a1e6f0a-1817-4a98-b02e-db8c9327d151.parquet";
constexpr char kDictionaryFile[] = "../shared/data/parquet/a2_pw_snappy_dict_v1.parquet";

void BM_ParseParquet(benchmark::State& state, const char* path) {
  const absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) {
    state.SkipWithError(std::string(bytes.status().message()).c_str());
    return;
  }
  const absl::StatusOr<FileMetaData> meta = ParseParquetFooter(*bytes, path);
  if (!meta.ok()) {
    state.SkipWithError(std::string(meta.status().message()).c_str());
    return;
  }
  int64_t uncompressed = 0;
  for (const RowGroup& group : meta->row_groups) {
    for (const ColumnChunk& chunk : group.columns) {
      uncompressed += chunk.meta_data->total_uncompressed_size;
    }
  }
  for (auto _ : state) {
    absl::StatusOr<ParquetTable> table = ParseParquet(*bytes, path);
    if (!table.ok()) {
      state.SkipWithError(std::string(table.status().message()).c_str());
      return;
    }
    benchmark::DoNotOptimize(table->num_rows);
  }
  state.SetBytesProcessed(state.iterations() * uncompressed);
}

BENCHMARK_CAPTURE(BM_ParseParquet, real_a2_snappy_plain, kRealA2);
BENCHMARK_CAPTURE(BM_ParseParquet, corpus_snappy_dictionary, kDictionaryFile);

}  // namespace
}  // namespace trajbench::argoverse2
