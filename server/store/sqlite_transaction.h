// SqliteTransaction: a transaction on a SqliteDb that rolls back unless committed.
//
// Write transactions start with BEGIN IMMEDIATE (the write lock is taken up front, so a
// transaction never fails half-way on a lock upgrade); read transactions with BEGIN (a WAL
// snapshot that several statements share).
#ifndef TRAJBENCH_SERVER_STORE_SQLITE_TRANSACTION_H_
#define TRAJBENCH_SERVER_STORE_SQLITE_TRANSACTION_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/store/sqlite_db.h"

namespace trajbench::store {

class SqliteTransaction {
 public:
  enum class Mode { kRead, kWrite };

  static absl::StatusOr<SqliteTransaction> Begin(SqliteDb& db, Mode mode, std::string_view what);
  ~SqliteTransaction();
  SqliteTransaction(SqliteTransaction&& other) noexcept;
  SqliteTransaction& operator=(SqliteTransaction&&) = delete;
  SqliteTransaction(const SqliteTransaction&) = delete;
  SqliteTransaction& operator=(const SqliteTransaction&) = delete;

  absl::Status Commit();

 private:
  SqliteTransaction(SqliteDb* db, std::string what) : db_(db), what_(std::move(what)) {}
  SqliteDb* db_;  // null once committed or moved from
  std::string what_;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_SQLITE_TRANSACTION_H_
