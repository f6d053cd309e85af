#include "clients/cli/import_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/cache/scene_cache_writer.h"
#include "datasets/homogenize/step_window.h"
#include "datasets/homogenize/task.h"
#include "datasets/scene/raw_sources.h"
#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/tfrecord_reader.h"
#include "waymo/scenario.pb.h"

namespace trajbench::cli {
namespace {

constexpr int64_t kBatchSize = 64;
constexpr char kProtocol[] = "trajbench-homogenize-1";

// One unit of work: where the raw scene comes from and, for WO, the record bytes.
struct WorkItem {
  std::string where;   // directory, or "shard@offset"
  std::string record;  // WO only
};

absl::StatusOr<scene::RawScene> ReadRawScene(scene::DatasetId dataset, const WorkItem& item) {
  if (dataset == scene::DatasetId::kArgoverse2) return argoverse2::ReadA2ScenarioDir(item.where);
  waymo::Scenario scenario;
  if (!scenario.ParseFromString(item.record)) {
    return absl::DataLossError(absl::StrCat(item.where, ": record is not a Waymo Scenario"));
  }
  absl::StatusOr<scene::RawScene> raw = waymo::RawSceneFromScenario(scenario);
  if (!raw.ok()) {
    return absl::Status(raw.status().code(),
                        absl::StrCat(item.where, ": ", std::string(raw.status().message())));
  }
  return raw;
}

// Reads the next WO records across the shards, at most `limit` of them. A shard whose framing is
// broken (bad CRC, truncation) ends the stream with that error, or, when `skip_broken_shards` is
// set, is reported to `on_broken` and left for the next shard (its remaining records are lost).
class WoRecordStream {
 public:
  WoRecordStream(std::vector<std::string> shards, bool skip_broken_shards,
                 std::function<void(const absl::Status&)> on_broken)
      : shards_(std::move(shards)),
        skip_broken_shards_(skip_broken_shards),
        on_broken_(std::move(on_broken)) {}

  absl::Status NextBatch(int64_t limit, std::vector<WorkItem>& batch) {
    while (static_cast<int64_t>(batch.size()) < limit) {
      if (!reader_) {
        if (next_shard_ == shards_.size()) return absl::OkStatus();
        absl::StatusOr<waymo::TfRecordReader> reader =
            waymo::TfRecordReader::Open(shards_[next_shard_++]);
        if (!reader.ok()) {
          if (!skip_broken_shards_) return reader.status();
          on_broken_(reader.status());
          continue;
        }
        reader_.emplace(std::move(*reader));
      }
      WorkItem item;
      absl::StatusOr<bool> more = reader_->Next(&item.record);
      if (!more.ok()) {
        if (!skip_broken_shards_) return more.status();
        on_broken_(more.status());
        reader_.reset();
        continue;
      }
      if (!*more) {
        reader_.reset();
        continue;
      }
      item.where = absl::StrCat(reader_->path(), "@", reader_->record_offset());
      batch.push_back(std::move(item));
    }
    return absl::OkStatus();
  }

 private:
  std::vector<std::string> shards_;
  bool skip_broken_shards_;
  std::function<void(const absl::Status&)> on_broken_;
  size_t next_shard_ = 0;
  std::optional<waymo::TfRecordReader> reader_;
};

struct ItemResult {
  absl::Status status;
  homogenize::HomogenizeOutcome outcome;
};

void ProcessBatch(const ImportOptions& options, const std::vector<WorkItem>& batch,
                  std::vector<ItemResult>& results) {
  results.assign(batch.size(), ItemResult{});
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < batch.size(); i = next++) {
      absl::StatusOr<scene::RawScene> raw = ReadRawScene(options.dataset, batch[i]);
      if (!raw.ok()) {
        results[i].status = raw.status();
        continue;
      }
      absl::StatusOr<homogenize::HomogenizeOutcome> outcome =
          homogenize::Homogenize(*raw, options.homogenize);
      if (!outcome.ok()) {
        results[i].status = absl::Status(
            outcome.status().code(),
            absl::StrCat(batch[i].where, ": ", std::string(outcome.status().message())));
        continue;
      }
      results[i].outcome = std::move(*outcome);
    }
  };
  const int helpers = std::clamp<int>(options.threads, 1, static_cast<int>(batch.size())) - 1;
  std::vector<std::thread> threads;
  threads.reserve(helpers);
  for (int t = 0; t < helpers; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();
}

}  // namespace

absl::StatusOr<ImportSummary> RunImport(
    const ImportOptions& requested, const std::function<void(int64_t, int64_t)>& progress,
    const std::function<void(const absl::Status&)>& on_skipped) {
  if (requested.threads < 1) return absl::InvalidArgumentError("--threads must be at least 1");
  ImportOptions options = requested;
  if (!options.homogenize.horizon_steps) {
    options.homogenize.horizon_steps = homogenize::DefaultHorizonSteps(options.dataset);
  }
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<scene::RawSources> sources = scene::FindRawSources(options.raw_paths);
  if (!sources.ok()) return sources.status();
  const bool a2 = options.dataset == scene::DatasetId::kArgoverse2;
  if (a2 && sources->a2_scenario_dirs.empty()) {
    return absl::NotFoundError("--dataset a2: no A2 scenario directory under the --raw paths");
  }
  if (!a2 && sources->wo_shards.empty()) {
    return absl::NotFoundError("--dataset wo: no WO *.tfrecord* shard under the --raw paths");
  }

  cache::CacheHeader header;
  header.protocol = kProtocol;
  header.task = homogenize::TaskName(options.homogenize.task);
  header.source = options.dataset;
  header.split = options.split;
  header.num_history_steps = options.homogenize.num_history_steps;
  header.horizon_steps = *options.homogenize.horizon_steps;
  header.created_by = absl::StrCat("trajbench ", TRAJBENCH_VERSION, " import");
  absl::StatusOr<std::unique_ptr<cache::SceneCacheWriter>> writer =
      cache::SceneCacheWriter::Create(options.out, header);
  if (!writer.ok()) return writer.status();

  ImportSummary summary;
  const int64_t total = a2 ? static_cast<int64_t>(sources->a2_scenario_dirs.size()) : 0;
  WoRecordStream records(sources->wo_shards, options.skip_invalid,
                         [&summary, &on_skipped](const absl::Status& status) {
                           ++summary.report.scenes_in;
                           ++summary.report.dropped["invalid_input"];
                           if (on_skipped) on_skipped(status);
                         });
  size_t next_dir = 0;
  std::vector<WorkItem> batch;
  std::vector<ItemResult> results;
  while (true) {
    batch.clear();
    if (a2) {
      for (; next_dir < sources->a2_scenario_dirs.size() &&
             static_cast<int64_t>(batch.size()) < kBatchSize;
           ++next_dir) {
        batch.push_back(WorkItem{sources->a2_scenario_dirs[next_dir], {}});
      }
    } else if (absl::Status status = records.NextBatch(kBatchSize, batch); !status.ok()) {
      return status;
    }
    if (batch.empty()) break;
    ProcessBatch(options, batch, results);
    for (ItemResult& result : results) {
      if (!result.status.ok()) {
        if (!options.skip_invalid) return result.status;
        ++summary.report.scenes_in;
        ++summary.report.dropped["invalid_input"];
        if (on_skipped) on_skipped(result.status);
        continue;
      }
      if (result.outcome.scene) {
        if (absl::Status status = (*writer)->Append(*result.outcome.scene); !status.ok()) {
          return status;
        }
      }
      summary.report.Add(result.outcome);
    }
    if (progress) progress(summary.report.scenes_in, total);
  }
  if (absl::Status status = (*writer)->Finish(summary.report.dropped); !status.ok()) return status;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace trajbench::cli
