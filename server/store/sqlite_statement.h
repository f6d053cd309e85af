// SqliteStatement: one prepared statement of a SqliteDb (finalized on destruction). Bind by
// 1-based index, Step through the rows, read columns by 0-based index.
//
// NaN: SQLite stores a NaN REAL as NULL. BindDouble binds NaN as NULL on purpose and
// ColumnDouble reads NULL back as NaN, so a NaN value survives the round trip; ColumnOptional
// reads NULL as "no value".
#ifndef TRAJBENCH_SERVER_STORE_SQLITE_STATEMENT_H_
#define TRAJBENCH_SERVER_STORE_SQLITE_STATEMENT_H_

#include <sqlite3.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/store/sqlite_db.h"

namespace trajbench::store {

class SqliteStatement {
 public:
  // Prepares `sql` on `db`; `what` names the operation in every error of this statement.
  static absl::StatusOr<SqliteStatement> Prepare(SqliteDb& db, std::string_view sql,
                                                 std::string_view what);
  ~SqliteStatement();
  SqliteStatement(SqliteStatement&& other) noexcept;
  SqliteStatement& operator=(SqliteStatement&&) = delete;
  SqliteStatement(const SqliteStatement&) = delete;
  SqliteStatement& operator=(const SqliteStatement&) = delete;

  SqliteStatement& BindInt(int index, int64_t value);
  SqliteStatement& BindDouble(int index, double value);
  SqliteStatement& BindOptional(int index, const std::optional<double>& value);
  SqliteStatement& BindText(int index, std::string_view value);

  // true: a row is available; false: done. Errors (including a failed bind) as Status.
  absl::StatusOr<bool> Step();
  // Steps a statement that returns no rows.
  absl::Status Run();
  // Clears the bindings and rewinds, for running the statement again.
  void Reset();

  int64_t ColumnInt(int column) const;
  double ColumnDouble(int column) const;
  std::optional<double> ColumnOptional(int column) const;
  std::string ColumnText(int column) const;
  bool ColumnIsNull(int column) const;

 private:
  SqliteStatement(SqliteDb* db, sqlite3_stmt* statement, std::string what)
      : db_(db), statement_(statement), what_(std::move(what)) {}
  void Note(int rc);

  SqliteDb* db_;
  sqlite3_stmt* statement_;
  std::string what_;
  int bind_error_ = SQLITE_OK;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_SQLITE_STATEMENT_H_
