// ReaderPool: read-only use of extra connections to the store's database. Acquire hands out an
// idle connection (opening a new one when none is idle) for the lifetime of the returned lease;
// the lease puts it back. With WAL journaling these readers see committed snapshots and never
// block the writer connection. Safe to use from any thread.
#ifndef TRAJBENCH_SERVER_STORE_READER_POOL_H_
#define TRAJBENCH_SERVER_STORE_READER_POOL_H_

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/store/sqlite_db.h"

namespace trajbench::store {

class ReaderPool {
 public:
  class Lease {
   public:
    Lease(ReaderPool* pool, std::unique_ptr<SqliteDb> db) : pool_(pool), db_(std::move(db)) {}
    ~Lease();
    Lease(Lease&&) noexcept = default;
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    Lease& operator=(Lease&&) = delete;
    SqliteDb& db() { return *db_; }

   private:
    ReaderPool* pool_;
    std::unique_ptr<SqliteDb> db_;
  };

  ReaderPool(std::string path, int busy_timeout_ms, size_t max_idle)
      : path_(std::move(path)), busy_timeout_ms_(busy_timeout_ms), max_idle_(max_idle) {}

  absl::StatusOr<Lease> Acquire();

 private:
  void Release(std::unique_ptr<SqliteDb> db);

  const std::string path_;
  const int busy_timeout_ms_;
  const size_t max_idle_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<SqliteDb>> idle_;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_READER_POOL_H_
