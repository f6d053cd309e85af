#include "server/store/reader_pool.h"

#include <utility>

namespace trajbench::store {

ReaderPool::Lease::~Lease() {
  if (db_ != nullptr) pool_->Release(std::move(db_));
}

absl::StatusOr<ReaderPool::Lease> ReaderPool::Acquire() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!idle_.empty()) {
      std::unique_ptr<SqliteDb> db = std::move(idle_.back());
      idle_.pop_back();
      return Lease(this, std::move(db));
    }
  }
  absl::StatusOr<std::unique_ptr<SqliteDb>> db = SqliteDb::Open(path_, busy_timeout_ms_);
  if (!db.ok()) return db.status();
  if (absl::Status set = (*db)->Exec("PRAGMA foreign_keys=ON", "configuring a reader"); !set.ok()) {
    return set;
  }
  return Lease(this, *std::move(db));
}

void ReaderPool::Release(std::unique_ptr<SqliteDb> db) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (idle_.size() < max_idle_) idle_.push_back(std::move(db));
}

}  // namespace trajbench::store
