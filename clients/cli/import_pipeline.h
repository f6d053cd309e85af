// The import pipeline behind `trajbench import`: raw dataset files -> RawScene -> homogenized Scene
// -> scene cache, on several threads, with every drop counted.
//
// Scenes are read and homogenized in batches: a batch of work items (A2 scenario directories, or
// WO records read from the shards in file order) is processed by `threads` workers, and the
// results are appended to the cache in input order, so the cache is the same for any thread count.
// The cache file appears only when the whole import succeeded (the writer renames a temporary
// file at the end). A raw scene that cannot be read or fails validation stops the import with that
// error, unless `skip_invalid` is set: then it is counted under dropped["invalid_input"] and its
// error is passed to `on_skipped`. A WO shard whose framing breaks (CRC mismatch, truncation) is
// one such scene: the records after the break cannot be found, so the rest of that shard is lost.
// Errors name the scenario directory or the shard and record offset.
#ifndef TRAJBENCH_CLIENTS_CLI_IMPORT_PIPELINE_H_
#define TRAJBENCH_CLIENTS_CLI_IMPORT_PIPELINE_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/homogenize/homogenize_report.h"
#include "datasets/homogenize/homogenizer.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::cli {

struct ImportOptions {
  scene::DatasetId dataset = scene::DatasetId::kArgoverse2;
  std::vector<std::string> raw_paths;
  homogenize::HomogenizeOptions homogenize;
  int threads = 1;
  std::string out;
  std::string split = "val";
  bool skip_invalid = false;
};

struct ImportSummary {
  homogenize::HomogenizeReport report;
  double seconds = 0.0;
};

// `progress(done, total)` is called from the calling thread after each batch; total is 0 while it
// is unknown (WO shards are read as they go).
absl::StatusOr<ImportSummary> RunImport(
    const ImportOptions& options, const std::function<void(int64_t, int64_t)>& progress = {},
    const std::function<void(const absl::Status&)>& on_skipped = {});

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_IMPORT_PIPELINE_H_
