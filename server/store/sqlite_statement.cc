#include "server/store/sqlite_statement.h"

#include <cmath>
#include <limits>
#include <utility>

#include "absl/strings/str_cat.h"

namespace trajbench::store {

absl::StatusOr<SqliteStatement> SqliteStatement::Prepare(SqliteDb& db, std::string_view sql,
                                                         std::string_view what) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db.handle(), sql.data(), static_cast<int>(sql.size()), &statement,
                         nullptr) != SQLITE_OK) {
    return db.Error(absl::StrCat(std::string(what), ": preparing"));
  }
  return SqliteStatement(&db, statement, std::string(what));
}

SqliteStatement::~SqliteStatement() { sqlite3_finalize(statement_); }

SqliteStatement::SqliteStatement(SqliteStatement&& other) noexcept
    : db_(other.db_),
      statement_(std::exchange(other.statement_, nullptr)),
      what_(std::move(other.what_)),
      bind_error_(other.bind_error_) {}

void SqliteStatement::Note(int rc) {
  if (rc != SQLITE_OK && bind_error_ == SQLITE_OK) bind_error_ = rc;
}

SqliteStatement& SqliteStatement::BindInt(int index, int64_t value) {
  Note(sqlite3_bind_int64(statement_, index, value));
  return *this;
}

SqliteStatement& SqliteStatement::BindDouble(int index, double value) {
  Note(std::isnan(value) ? sqlite3_bind_null(statement_, index)
                         : sqlite3_bind_double(statement_, index, value));
  return *this;
}

SqliteStatement& SqliteStatement::BindOptional(int index, const std::optional<double>& value) {
  if (!value.has_value()) {
    Note(sqlite3_bind_null(statement_, index));
    return *this;
  }
  return BindDouble(index, *value);
}

SqliteStatement& SqliteStatement::BindText(int index, std::string_view value) {
  Note(sqlite3_bind_text64(statement_, index, value.data(), value.size(), SQLITE_TRANSIENT,
                           SQLITE_UTF8));
  return *this;
}

absl::StatusOr<bool> SqliteStatement::Step() {
  if (bind_error_ != SQLITE_OK) {
    return absl::InternalError(absl::StrCat(what_, " (", db_->path(), "): binding a value: ",
                                            std::string(sqlite3_errstr(bind_error_))));
  }
  const int rc = sqlite3_step(statement_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  return db_->Error(what_);
}

absl::Status SqliteStatement::Run() {
  absl::StatusOr<bool> row = Step();
  if (!row.ok()) return row.status();
  return absl::OkStatus();
}

void SqliteStatement::Reset() {
  sqlite3_reset(statement_);
  sqlite3_clear_bindings(statement_);
  bind_error_ = SQLITE_OK;
}

int64_t SqliteStatement::ColumnInt(int column) const {
  return sqlite3_column_int64(statement_, column);
}

double SqliteStatement::ColumnDouble(int column) const {
  if (ColumnIsNull(column)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(statement_, column);
}

std::optional<double> SqliteStatement::ColumnOptional(int column) const {
  if (ColumnIsNull(column)) return std::nullopt;
  return sqlite3_column_double(statement_, column);
}

std::string SqliteStatement::ColumnText(int column) const {
  const unsigned char* text = sqlite3_column_text(statement_, column);
  if (text == nullptr) return {};
  return std::string(reinterpret_cast<const char*>(text),
                     static_cast<size_t>(sqlite3_column_bytes(statement_, column)));
}

bool SqliteStatement::ColumnIsNull(int column) const {
  return sqlite3_column_type(statement_, column) == SQLITE_NULL;
}

}  // namespace trajbench::store
