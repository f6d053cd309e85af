#include "server/suites/suite_run.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/scene/status_macros.h"
#include "nlohmann/json.hpp"
#include "server/eval/evaluator.h"
#include "server/metrics/stats/scene_subsets.h"

namespace trajbench::suites {
namespace {

// One Evaluate call of the suite: a scope ("id" / "ood") and a subset.
struct SplitRun {
  std::string scope;
  eval::SubsetKind subset = eval::SubsetKind::kAll;
  const SuiteSplit* split = nullptr;
  std::string label;             // "id", "ood.r20p"
  int64_t estimated_scenes = 0;  // before the run reports its own count
};

// The metric name of a row: prefixed by the subset unless it is all.
std::string RowName(eval::SubsetKind subset, const std::string& metric) {
  if (subset == eval::SubsetKind::kAll) return metric;
  return absl::StrCat(eval::SubsetKindName(subset), ".", metric);
}

// Scenes a subset of `n` scenes will predict: all n; r20p round(n / 5) (scene_subsets.h); c500
// at most 500 (fewer when some scenes' constant-velocity score fails; known once the run starts).
int64_t EstimatedScenes(eval::SubsetKind subset, int64_t n) {
  switch (subset) {
    case eval::SubsetKind::kAll:
      return n;
    case eval::SubsetKind::kR20P:
      return (n + 2) / 5;
    case eval::SubsetKind::kC500:
      return std::min<int64_t>(n, static_cast<int64_t>(metrics::kC500Count));
  }
  return n;
}

// Nearest-rank percentile (q in (0, 1]) as the evaluator computes it; 0 for no values.
double NearestRank(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::clamp<size_t>(rank, 1, values.size()) - 1];
}

// Sums the progress of every run into one count over the suite. The total is the sum of each
// run's count (its own once it reported, the estimate before), never decreasing.
class SuiteProgressTracker {
 public:
  SuiteProgressTracker(const std::vector<SplitRun>& runs, SuiteProgress progress)
      : progress_(std::move(progress)) {
    for (const SplitRun& run : runs) totals_.push_back(run.estimated_scenes);
  }

  void Report(size_t run, const std::string& label, int64_t done, int64_t failed, int64_t total) {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    totals_[run] = total;
    int64_t sum = 0;
    for (const int64_t count : totals_) sum += count;
    reported_total_ = std::max(reported_total_, sum);
    progress_(label, finished_done_ + done, finished_failed_ + failed, reported_total_);
  }

  // Run `run` ended with `done` scenes of which `failed` failed.
  void Finish(size_t run, int64_t done, int64_t failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    totals_[run] = done;
    finished_done_ += done;
    finished_failed_ += failed;
  }

  void Start(const std::string& label) {
    if (!progress_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    int64_t sum = 0;
    for (const int64_t count : totals_) sum += count;
    reported_total_ = std::max(reported_total_, sum);
    progress_(label, finished_done_, finished_failed_, reported_total_);
  }

 private:
  SuiteProgress progress_;
  std::mutex mutex_;
  std::vector<int64_t> totals_;
  int64_t finished_done_ = 0;
  int64_t finished_failed_ = 0;
  int64_t reported_total_ = 0;
};

void AddScopeRows(const std::string& scope, eval::SubsetKind subset, const eval::EvalResult& result,
                  std::vector<store::MetricRow>& rows) {
  for (const auto& [metric, value] : result.metrics) {
    store::MetricRow row{scope, RowName(subset, metric), value, std::nullopt, std::nullopt};
    if (const auto ci = result.ci95.find(metric); ci != result.ci95.end()) {
      row.ci_low = ci->second.first;
      row.ci_high = ci->second.second;
    }
    rows.push_back(std::move(row));
  }
}

void AddDeltaRows(eval::SubsetKind subset, const eval::EvalComparison& comparison,
                  std::vector<store::MetricRow>& rows) {
  for (const auto& [metric, delta] : comparison.delta) {
    rows.push_back(store::MetricRow{"delta", RowName(subset, metric), delta.absolute, std::nullopt,
                                    std::nullopt});
    if (delta.relative_percent.has_value()) {
      rows.push_back(store::MetricRow{"delta_percent", RowName(subset, metric),
                                      *delta.relative_percent, std::nullopt, std::nullopt});
    }
  }
}

store::SplitSummary Summary(const SplitRun& run, const eval::EvalResult& result) {
  return store::SplitSummary{run.scope,
                             eval::SubsetKindName(run.subset),
                             run.split->name,
                             result.scenes,
                             result.failed_scenes,
                             result.predict_ms_p50,
                             result.predict_ms_p95,
                             result.wall_seconds};
}

// The ID split's scenes (subset all): scored rows with their values, failed ones with the reason.
std::vector<store::SceneRow> SceneRows(const eval::EvalResult& result) {
  std::map<std::string, store::SceneRow> rows;
  const auto predict_ms = [&result](const std::string& scene_id) {
    const auto it = result.predict_ms.find(scene_id);
    return it == result.predict_ms.end() ? 0.0 : it->second;
  };
  for (const auto& [scene_id, metrics] : result.per_scene.rows()) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [key, value] : metrics.values) values[key] = value.value();
    rows[scene_id] =
        store::SceneRow{scene_id, false, "", predict_ms(scene_id),
                        values.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)};
  }
  for (const eval::SceneFailure& failure : result.failures) {
    rows[failure.scene_id] =
        store::SceneRow{failure.scene_id, true, failure.reason, predict_ms(failure.scene_id), "{}"};
  }
  std::vector<store::SceneRow> ordered;
  ordered.reserve(rows.size());
  for (auto& [scene_id, row] : rows) ordered.push_back(std::move(row));
  return ordered;
}

}  // namespace

absl::StatusOr<store::SubmissionResults> RunSuite(const SuiteConfig& suite,
                                                  predictor::Predictor& predictor,
                                                  const SuiteRunOptions& options) {
  std::vector<std::pair<std::string, const SuiteSplit*>> splits = {{"id", &suite.id}};
  if (suite.has_ood()) splits.emplace_back("ood", &suite.ood);
  std::vector<SplitRun> runs;
  for (const auto& [scope, split] : splits) {
    absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
        cache::SceneCacheReader::Open(split->cache_path);
    if (!reader.ok()) {
      return absl::Status(reader.status().code(),
                          absl::StrCat("suite '", suite.name, "' split ", scope, ": ",
                                       std::string(reader.status().message())));
    }
    for (const eval::SubsetKind subset : suite.subsets) {
      const std::string label = subset == eval::SubsetKind::kAll
                                    ? scope
                                    : absl::StrCat(scope, ".", eval::SubsetKindName(subset));
      runs.push_back(
          SplitRun{scope, subset, split, label, EstimatedScenes(subset, (*reader)->size())});
    }
  }

  eval::EvalOptions base;
  base.task = suite.task;
  base.horizon_steps = suite.horizon_steps;
  if (suite.task == homogenize::Task::kSimAgents) {
    base.num_rollouts = suite.num_modes;
  } else {
    base.num_modes = suite.num_modes;
  }
  base.seed = suite.seed;
  base.threads = options.threads > 0 ? options.threads : suite.threads;
  base.policy = eval::FailurePolicy::kCountFailed;
  base.stationary_postprocess = true;

  SuiteProgressTracker tracker(runs, options.progress);
  std::vector<eval::EvalResult> results;
  for (size_t i = 0; i < runs.size(); ++i) {
    const SplitRun& run = runs[i];
    eval::EvalOptions eval_options = base;
    eval_options.subset = run.subset;
    const std::string label = run.label;
    eval_options.progress = [&tracker, i, label](int64_t done, int64_t failed, int64_t total) {
      tracker.Report(i, label, done, failed, total);
    };
    tracker.Start(label);
    absl::StatusOr<eval::EvalResult> result =
        eval::Evaluate(run.split->cache_path, predictor, eval_options);
    if (!result.ok()) {
      return absl::Status(
          result.status().code(),
          absl::StrCat("suite '", suite.name, "' split ", label, " (", run.split->name,
                       "): ", std::string(result.status().message())));
    }
    tracker.Finish(i, result->scenes, result->failed_scenes);
    results.push_back(*std::move(result));
  }

  store::SubmissionResults out;
  std::vector<double> every_call;
  for (size_t i = 0; i < runs.size(); ++i) {
    out.splits.push_back(Summary(runs[i], results[i]));
    AddScopeRows(runs[i].scope, runs[i].subset, results[i], out.metrics);
    for (const auto& [scene_id, ms] : results[i].predict_ms) every_call.push_back(ms);
  }
  // Runs are ordered: the ID subsets, then the OoD subsets (if any) in the same order.
  const size_t subsets = suite.subsets.size();
  for (size_t s = 0; s < subsets; ++s) {
    if (suite.subsets[s] == eval::SubsetKind::kAll) out.scenes = SceneRows(results[s]);
    if (!suite.has_ood()) continue;
    const eval::EvalComparison comparison =
        eval::CompareRuns(std::move(results[s]), std::move(results[subsets + s]));
    AddDeltaRows(suite.subsets[s], comparison, out.metrics);
  }
  out.predict_ms_p50 = NearestRank(every_call, 0.50);
  out.predict_ms_p95 = NearestRank(every_call, 0.95);
  return out;
}

}  // namespace trajbench::suites
