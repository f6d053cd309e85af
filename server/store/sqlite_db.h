// SqliteDb: one owned SQLite connection (closed on destruction), opened in full read-write mode
// with a busy timeout, plus Exec for statements without results. Errors name the operation, the
// database path and SQLite's message.
//
// A connection is used by one thread at a time (the store hands out connections under its locks).
#ifndef TRAJBENCH_SERVER_STORE_SQLITE_DB_H_
#define TRAJBENCH_SERVER_STORE_SQLITE_DB_H_

#include <sqlite3.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::store {

class SqliteDb {
 public:
  // Opens (creating when absent) the database at `path`; waits up to busy_timeout_ms for locks.
  static absl::StatusOr<std::unique_ptr<SqliteDb>> Open(const std::string& path,
                                                        int busy_timeout_ms);
  ~SqliteDb();
  SqliteDb(const SqliteDb&) = delete;
  SqliteDb& operator=(const SqliteDb&) = delete;

  // Runs one or more statements that return no rows; `what` names the operation in errors.
  absl::Status Exec(std::string_view sql, std::string_view what);
  // An error status for the last failure on this connection: "<what>: <sqlite message>".
  absl::Status Error(std::string_view what) const;

  sqlite3* handle() const { return db_; }
  const std::string& path() const { return path_; }
  // Rows changed by the last INSERT / UPDATE / DELETE.
  int64_t changes() const;
  int64_t last_insert_rowid() const;

 private:
  SqliteDb(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_;
  std::string path_;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_SQLITE_DB_H_
