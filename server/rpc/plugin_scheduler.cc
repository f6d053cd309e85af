#include "server/rpc/plugin_scheduler.h"

#include <algorithm>
#include <memory>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "server/plugin_host/plugin_host.h"
#include "server/rpc/submission_failure.h"
#include "server/suites/suite_run.h"

namespace trajbench::rpc {
namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Forwards to the plugin until the drain deadline has passed, then answers Unavailable so that
// the runner stops.
class DrainingPredictor : public predictor::Predictor {
 public:
  DrainingPredictor(predictor::Predictor& inner, const std::atomic<int64_t>& drain_deadline_ns)
      : inner_(inner), drain_deadline_ns_(drain_deadline_ns) {}

  const predictor::PredictorInfo& info() const override { return inner_.info(); }

  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override {
    const int64_t deadline = drain_deadline_ns_.load();
    if (deadline != 0 && SteadyNowNs() >= deadline) {
      refused_ = true;
      return absl::UnavailableError(
          absl::StrCat("scene ", input.scene_id, ": ", kShutdownFailureReason));
    }
    return inner_.Predict(input, request);
  }

  // Whether a call was refused because the drain deadline had passed.
  bool refused() const { return refused_.load(); }

 private:
  predictor::Predictor& inner_;
  const std::atomic<int64_t>& drain_deadline_ns_;
  std::atomic<bool> refused_{false};
};

ProgressSnapshot Terminal(store::SubmissionStatus status, std::string reason) {
  ProgressSnapshot snapshot;
  snapshot.status = status;
  snapshot.failure_reason = std::move(reason);
  return snapshot;
}

}  // namespace

EvaluationEnd RecordEvaluationEnd(store::Store& store, int64_t id,
                                  const absl::StatusOr<store::SubmissionResults>& outcome,
                                  int64_t now_unix_ms) {
  EvaluationEnd end;
  if (!outcome.ok()) {
    end.failure_reason = std::string(outcome.status().message());
  } else if (const absl::Status finished = store.FinishSubmission(id, *outcome, now_unix_ms);
             finished.ok()) {
    end.status = store::SubmissionStatus::kFinished;
    return end;
  } else {
    end.failure_reason = absl::StrCat("storing the results failed: ", finished.message());
  }
  FailOrReport(store, id, end.failure_reason, now_unix_ms);
  return end;
}

PluginScheduler::PluginScheduler(ServerState state) : state_(state) {}

PluginScheduler::~PluginScheduler() { Stop(absl::ZeroDuration()); }

void PluginScheduler::Start() {
  const int count = std::max(1, state_.options->evaluation_workers);
  for (int i = 0; i < count; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

void PluginScheduler::Wake() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_wake_ = true;
  }
  wake_.notify_all();
}

void PluginScheduler::Stop(absl::Duration drain) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopping_) {
      stopping_ = true;
      drain_deadline_ns_.store(SteadyNowNs() +
                               std::max<int64_t>(1, absl::ToInt64Nanoseconds(drain)));
    }
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
  workers_.clear();
}

void PluginScheduler::WorkerLoop() {
  while (true) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (stopping_) return;
    }
    absl::StatusOr<std::optional<store::Submission>> claimed =
        state_.store->ClaimNextQueued(NowUnixMs());
    if (claimed.ok() && claimed->has_value()) {
      Evaluate(**claimed);
      continue;
    }
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, std::chrono::seconds(1), [this] { return stopping_ || pending_wake_; });
    pending_wake_ = false;
  }
}

void PluginScheduler::Evaluate(const store::Submission& submission) {
  const auto fail = [&](const std::string& reason) {
    FailOrReport(*state_.store, submission.id, reason, NowUnixMs());
    state_.progress->Publish(submission.id, Terminal(store::SubmissionStatus::kFailed, reason));
  };
  const suites::SuiteConfig* suite = state_.config->FindSuite(submission.suite);
  if (suite == nullptr) {
    fail(absl::StrCat("suite '", submission.suite, "' is not configured on this server"));
    return;
  }
  plugin_host::PluginHostOptions host;
  host.library_path = submission.plugin_path;
  host.config_json = submission.config_json.empty() ? "{}" : submission.config_json;
  host.isolation = plugin_host::Isolation::kProcess;
  host.instances = std::max(1, suite->threads);
  host.deadline = absl::Milliseconds(suite->deadline_ms);
  host.address_space_bytes = suite->memory_limit_mb << 20;
  host.worker_path = state_.options->plugin_worker_path;
  absl::StatusOr<std::unique_ptr<plugin_host::PluginPredictor>> plugin =
      plugin_host::OpenPluginPredictor(host);
  if (!plugin.ok()) {
    fail(absl::StrCat("opening the plugin failed: ", plugin.status().message()));
    return;
  }
  DrainingPredictor predictor(**plugin, drain_deadline_ns_);

  const auto started = std::chrono::steady_clock::now();
  std::mutex last_mutex;
  int64_t last_done = 0;
  int64_t last_failed = 0;
  int64_t last_total = 0;
  suites::SuiteRunOptions options;
  options.progress = [&](const std::string& split, int64_t done, int64_t failed, int64_t total) {
    // Callbacks come from several runner threads: publish under the lock, never going back.
    std::lock_guard<std::mutex> lock(last_mutex);
    if (done < last_done) return;
    last_done = done;
    last_failed = failed;
    last_total = total;
    ProgressSnapshot snapshot;
    snapshot.status = store::SubmissionStatus::kRunning;
    snapshot.split = split;
    snapshot.done = done;
    snapshot.failed = failed;
    snapshot.total = total;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (seconds > 0.0 && done > 0) {
      snapshot.scenes_per_second = static_cast<double>(done) / seconds;
      snapshot.eta_seconds = static_cast<double>(total - done) / snapshot.scenes_per_second;
    }
    state_.progress->Publish(submission.id, std::move(snapshot));
  };
  ProgressSnapshot first;
  first.status = store::SubmissionStatus::kRunning;
  state_.progress->Publish(submission.id, first);

  absl::StatusOr<store::SubmissionResults> results = suites::RunSuite(*suite, predictor, options);
  plugin->reset();
  if (predictor.refused()) {
    fail(kShutdownFailureReason);
    return;
  }
  const EvaluationEnd end = RecordEvaluationEnd(*state_.store, submission.id, results, NowUnixMs());
  ProgressSnapshot last = Terminal(end.status, end.failure_reason);
  {
    std::lock_guard<std::mutex> lock(last_mutex);
    last.done = last_done;
    last.failed = last_failed;
    last.total = last_total;
  }
  state_.progress->Publish(submission.id, std::move(last));
}

}  // namespace trajbench::rpc
