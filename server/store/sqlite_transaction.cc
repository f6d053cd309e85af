#include "server/store/sqlite_transaction.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace trajbench::store {

absl::StatusOr<SqliteTransaction> SqliteTransaction::Begin(SqliteDb& db, Mode mode,
                                                           std::string_view what) {
  const absl::Status begun = db.Exec(mode == Mode::kWrite ? "BEGIN IMMEDIATE" : "BEGIN",
                                     absl::StrCat(std::string(what), ": beginning"));
  if (!begun.ok()) return begun;
  return SqliteTransaction(&db, std::string(what));
}

SqliteTransaction::~SqliteTransaction() {
  if (db_ != nullptr) db_->Exec("ROLLBACK", what_).IgnoreError();
}

SqliteTransaction::SqliteTransaction(SqliteTransaction&& other) noexcept
    : db_(std::exchange(other.db_, nullptr)), what_(std::move(other.what_)) {}

absl::Status SqliteTransaction::Commit() {
  SqliteDb* db = std::exchange(db_, nullptr);
  if (db == nullptr) return absl::FailedPreconditionError(absl::StrCat(what_, ": not active"));
  const absl::Status committed = db->Exec("COMMIT", absl::StrCat(what_, ": committing"));
  if (!committed.ok()) db->Exec("ROLLBACK", what_).IgnoreError();
  return committed;
}

}  // namespace trajbench::store
