#include "server/rpc/progress_board.h"

#include <chrono>
#include <utility>

namespace trajbench::rpc {

void ProgressBoard::Publish(int64_t id, ProgressSnapshot snapshot) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot.version = next_version_++;
    snapshots_[id] = std::move(snapshot);
  }
  changed_.notify_all();
}

std::optional<ProgressSnapshot> ProgressBoard::WaitNewer(int64_t id, uint64_t after_version,
                                                         absl::Duration timeout) {
  std::unique_lock<std::mutex> lock(mutex_);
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
}

}  // namespace trajbench::rpc
