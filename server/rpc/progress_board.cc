#include "server/rpc/progress_board.h"

#include <chrono>
#include <utility>

namespace trajbench::rpc {

namespace {

bool Ended(store::SubmissionStatus status) {
  return status == store::SubmissionStatus::kFinished || status == store::SubmissionStatus::kFailed;
}

}  // namespace

void ProgressBoard::Publish(int64_t id, ProgressSnapshot snapshot) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ForgetEndedLocked();
    snapshot.version = next_version_++;
    if (Ended(snapshot.status)) {
      ended_at_[id] = std::chrono::steady_clock::now();
    } else {
      ended_at_.erase(id);
    }
    snapshots_[id] = std::move(snapshot);
  }
  changed_.notify_all();
}

std::optional<ProgressSnapshot> ProgressBoard::WaitNewer(int64_t id, uint64_t after_version,
                                                         absl::Duration timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
  ForgetEndedLocked();
  const auto newer = [&] {
    const auto it = snapshots_.find(id);
    return it != snapshots_.end() && it->second.version > after_version;
  };
  changed_.wait_for(lock, absl::ToChronoMilliseconds(timeout), newer);
  const auto it = snapshots_.find(id);
  if (it == snapshots_.end()) return std::nullopt;
  return it->second;
}

void ProgressBoard::Forget(int64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  snapshots_.erase(id);
  ended_at_.erase(id);
}

void ProgressBoard::ForgetEndedLocked() {
  const auto oldest_kept = std::chrono::steady_clock::now() - absl::ToChronoNanoseconds(retention_);
  for (auto it = ended_at_.begin(); it != ended_at_.end();) {
    if (it->second < oldest_kept) {
      snapshots_.erase(it->first);
      it = ended_at_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace trajbench::rpc
