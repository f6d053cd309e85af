#include "server/rpc/concurrency_limit.h"

namespace trajbench::rpc {

ConcurrencyLimit::Slot::Slot(Slot&& other) noexcept : limit_(other.limit_) {
  other.limit_ = nullptr;
}

ConcurrencyLimit::Slot::~Slot() {
  if (limit_ != nullptr) limit_->Release();
}

std::optional<ConcurrencyLimit::Slot> ConcurrencyLimit::TryAcquire() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (held_ >= capacity_) return std::nullopt;
  ++held_;
  return Slot(this);
}

void ConcurrencyLimit::Release() {
  std::lock_guard<std::mutex> lock(mutex_);
  --held_;
}

}  // namespace trajbench::rpc
