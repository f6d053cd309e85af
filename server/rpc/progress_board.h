// ProgressBoard: the live progress of running submissions, in memory, for WatchSubmission. The
// evaluation (plugin scheduler or remote session) publishes; watchers wait for a newer version.
// Thread-safe. An entry whose status is finished or failed is forgotten once `retention` has
// passed since that Publish (checked at every Publish and WaitNewer), or at Forget; the store
// holds the durable state and a watcher of an id not on the board reads the store.
#ifndef TRAJBENCH_SERVER_RPC_PROGRESS_BOARD_H_
#define TRAJBENCH_SERVER_RPC_PROGRESS_BOARD_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "absl/time/time.h"
#include "server/store/store.h"

namespace trajbench::rpc {

struct ProgressSnapshot {
  uint64_t version = 0;  // increases with every Publish of the id
  store::SubmissionStatus status = store::SubmissionStatus::kQueued;
  std::string split;
  int64_t done = 0;
  int64_t failed = 0;
  int64_t total = 0;
  double scenes_per_second = 0.0;
  double eta_seconds = 0.0;
  std::string failure_reason;
};

inline constexpr absl::Duration kDefaultProgressRetention = absl::Minutes(2);

class ProgressBoard {
 public:
  explicit ProgressBoard(absl::Duration retention = kDefaultProgressRetention)
      : retention_(retention) {}

  // Sets the id's snapshot (the version is assigned here) and wakes its watchers.
  void Publish(int64_t id, ProgressSnapshot snapshot);
  // The id's snapshot once its version exceeds `after_version`, or the current one after
  // `timeout`; none when the id is not on the board.
  std::optional<ProgressSnapshot> WaitNewer(int64_t id, uint64_t after_version,
                                            absl::Duration timeout);
  void Forget(int64_t id);

 private:
  // Erases the entries that ended more than retention_ ago; mutex_ held.
  void ForgetEndedLocked();

  const absl::Duration retention_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<int64_t, ProgressSnapshot> snapshots_;
  std::map<int64_t, std::chrono::steady_clock::time_point> ended_at_;
  uint64_t next_version_ = 1;
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_PROGRESS_BOARD_H_
