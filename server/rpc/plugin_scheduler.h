// PluginScheduler: evaluates queued plugin submissions. `evaluation_workers` threads each claim
// the oldest queued submission from the store, open its library in the sandboxed plugin host
// (process isolation only, the suite's per-scene deadline and memory limit), run the suite
// (suites/suite_run.h) while publishing progress to the ProgressBoard, and finish or fail the
// submission with the reason. Every evaluation has its own worker processes, so a plugin that
// crashes or hangs touches only its own submission.
//
// Workers wait on a condition variable (Wake, after a submission was queued) and poll the store
// every second. Stop: no more claims; running evaluations get `drain` to finish; after that their
// predictor answers Unavailable (the runner stops) and the submission is marked failed "server
// shut down before the evaluation finished". Stop returns once every worker has ended.
#ifndef TRAJBENCH_SERVER_RPC_PLUGIN_SCHEDULER_H_
#define TRAJBENCH_SERVER_RPC_PLUGIN_SCHEDULER_H_

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "server/rpc/server_state.h"

namespace trajbench::rpc {

inline constexpr char kShutdownFailureReason[] = "server shut down before the evaluation finished";

// How an evaluation ended as recorded in the store.
struct EvaluationEnd {
  store::SubmissionStatus status = store::SubmissionStatus::kFailed;
  std::string failure_reason;  // failed only
};

// Records the end of submission `id`'s evaluation: `outcome` holds its results (FinishSubmission)
// or the failure (FailSubmission with the message as the reason). When finishing fails, the
// submission is failed with "storing the results failed: <error>"; when failing fails too, one
// line on stderr names the submission, the reason and the store's error. Returns finished, or
// failed with the reason.
EvaluationEnd RecordEvaluationEnd(store::Store& store, int64_t id,
                                  const absl::StatusOr<store::SubmissionResults>& outcome,
                                  int64_t now_unix_ms);

class PluginScheduler {
 public:
  explicit PluginScheduler(ServerState state);
  ~PluginScheduler();
  PluginScheduler(const PluginScheduler&) = delete;
  PluginScheduler& operator=(const PluginScheduler&) = delete;

  void Start();
  void Wake();
  void Stop(absl::Duration drain);

 private:
  void WorkerLoop();
  void Evaluate(const store::Submission& submission);

  ServerState state_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  bool pending_wake_ = false;
  // Steady-clock nanoseconds after which running evaluations stop; 0 while not draining.
  std::atomic<int64_t> drain_deadline_ns_{0};
  std::vector<std::thread> workers_;
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PLUGIN_SCHEDULER_H_
