// ConcurrencyLimit: at most `capacity` holders at once, refused rather than queued. TryAcquire
// returns a slot that gives its place back when destroyed, or none when every place is taken.
// Thread-safe; the limit must outlive its slots.
#ifndef TRAJBENCH_SERVER_RPC_CONCURRENCY_LIMIT_H_
#define TRAJBENCH_SERVER_RPC_CONCURRENCY_LIMIT_H_

#include <mutex>
#include <optional>

namespace trajbench::rpc {

class ConcurrencyLimit {
 public:
  class Slot {
   public:
    Slot(Slot&& other) noexcept;
    Slot& operator=(Slot&&) = delete;
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    ~Slot();

   private:
    friend class ConcurrencyLimit;
    explicit Slot(ConcurrencyLimit* limit) : limit_(limit) {}
    ConcurrencyLimit* limit_;
  };

  explicit ConcurrencyLimit(int capacity) : capacity_(capacity) {}
  ConcurrencyLimit(const ConcurrencyLimit&) = delete;
  ConcurrencyLimit& operator=(const ConcurrencyLimit&) = delete;

  std::optional<Slot> TryAcquire();
  int capacity() const { return capacity_; }

 private:
  void Release();

  const int capacity_;
  std::mutex mutex_;
  int held_ = 0;
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_CONCURRENCY_LIMIT_H_
