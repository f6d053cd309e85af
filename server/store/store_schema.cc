#include "server/store/store_schema.h"

#include <array>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/store/sqlite_statement.h"
#include "server/store/sqlite_transaction.h"

namespace trajbench::store {
namespace {

// Version 1: users / tokens, suites, submissions with their life cycle and efficiency figures,
// and the results. Indexes: the queue (status, id), the per-user limits (user, created) and
// (user, status), the listings (suite, id). leaderboard_rows is the ranking index: one row per
// metric row with a value (not NaN) of a finished submission, written in the finishing
// transaction, keyed so that a leaderboard page and its total are range scans of its key.
constexpr const char* kSchemaV1 = R"sql(
CREATE TABLE users(
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  created_unix_ms INTEGER NOT NULL);
CREATE TABLE tokens(
  id INTEGER PRIMARY KEY,
  user_id INTEGER NOT NULL REFERENCES users(id),
  sha256 TEXT NOT NULL UNIQUE,
  label TEXT NOT NULL,
  created_unix_ms INTEGER NOT NULL,
  revoked INTEGER NOT NULL DEFAULT 0);
CREATE TABLE suites(
  name TEXT PRIMARY KEY,
  config_json TEXT NOT NULL,
  updated_unix_ms INTEGER NOT NULL);
CREATE TABLE submissions(
  id INTEGER PRIMARY KEY,
  suite TEXT NOT NULL REFERENCES suites(name),
  user_id INTEGER NOT NULL REFERENCES users(id),
  kind TEXT NOT NULL CHECK (kind IN ('plugin', 'remote')),
  status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'finished', 'failed')),
  name TEXT NOT NULL,
  version TEXT NOT NULL,
  trained_on TEXT NOT NULL,
  parameter_count INTEGER NOT NULL,
  plugin_sha256 TEXT NOT NULL,
  plugin_path TEXT NOT NULL,
  config_json TEXT NOT NULL,
  metadata_json TEXT NOT NULL,
  failure_reason TEXT NOT NULL DEFAULT '',
  created_unix_ms INTEGER NOT NULL,
  started_unix_ms INTEGER NOT NULL DEFAULT 0,
  finished_unix_ms INTEGER NOT NULL DEFAULT 0,
  predict_ms_p50 REAL,
  predict_ms_p95 REAL);
CREATE INDEX submissions_queue ON submissions(status, id);
CREATE INDEX submissions_user_created ON submissions(user_id, created_unix_ms);
CREATE INDEX submissions_user_status ON submissions(user_id, status);
CREATE INDEX submissions_suite ON submissions(suite, id);
CREATE TABLE split_results(
  submission_id INTEGER NOT NULL REFERENCES submissions(id),
  scope TEXT NOT NULL,
  subset TEXT NOT NULL,
  dataset TEXT NOT NULL,
  scenes INTEGER NOT NULL,
  failed_scenes INTEGER NOT NULL,
  predict_ms_p50 REAL,
  predict_ms_p95 REAL,
  wall_seconds REAL,
  PRIMARY KEY(submission_id, scope, subset)) WITHOUT ROWID;
CREATE TABLE metric_results(
  submission_id INTEGER NOT NULL REFERENCES submissions(id),
  scope TEXT NOT NULL,
  metric TEXT NOT NULL,
  value REAL,
  ci_low REAL,
  ci_high REAL,
  PRIMARY KEY(submission_id, scope, metric)) WITHOUT ROWID;
CREATE TABLE leaderboard_rows(
  suite TEXT NOT NULL,
  scope TEXT NOT NULL,
  metric TEXT NOT NULL,
  value REAL NOT NULL,
  submission_id INTEGER NOT NULL REFERENCES submissions(id),
  PRIMARY KEY(suite, scope, metric, value, submission_id)) WITHOUT ROWID;
CREATE TABLE scene_results(
  submission_id INTEGER NOT NULL REFERENCES submissions(id),
  scene_id TEXT NOT NULL,
  failed INTEGER NOT NULL,
  failure_reason TEXT NOT NULL,
  predict_ms REAL,
  metrics_json TEXT NOT NULL,
  PRIMARY KEY(submission_id, scene_id)) WITHOUT ROWID;
)sql";

constexpr std::array<const char*, 1> kMigrations = {kSchemaV1};

absl::StatusOr<int> ReadVersion(SqliteDb& db) {
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteStatement statement,
                             SqliteStatement::Prepare(db, "SELECT MAX(version) FROM schema_version",
                                                      "reading the schema version"));
  TRAJBENCH_ASSIGN_OR_RETURN(bool row, statement.Step());
  if (!row || statement.ColumnIsNull(0)) return 0;
  return static_cast<int>(statement.ColumnInt(0));
}

}  // namespace

int LatestSchemaVersion() { return static_cast<int>(kMigrations.size()); }

absl::StatusOr<int> ApplyMigrations(SqliteDb& db) {
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteTransaction transaction,
        SqliteTransaction::Begin(db, SqliteTransaction::Mode::kWrite, "creating schema_version"));
    TRAJBENCH_RETURN_IF_ERROR(
        db.Exec("CREATE TABLE IF NOT EXISTS schema_version(version INTEGER NOT NULL)",
                "creating schema_version"));
    TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  }
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteTransaction transaction,
        SqliteTransaction::Begin(db, SqliteTransaction::Mode::kWrite, "migrating the schema"));
    TRAJBENCH_ASSIGN_OR_RETURN(const int version, ReadVersion(db));
    if (version > LatestSchemaVersion()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "the database ", db.path(), " has schema version ", version,
          ", newer than the newest version this build knows (", LatestSchemaVersion(), ")"));
    }
    if (version == LatestSchemaVersion()) return version;
    const std::string what = absl::StrCat("migrating the schema to version ", version + 1);
    TRAJBENCH_RETURN_IF_ERROR(db.Exec(kMigrations[version], what));
    TRAJBENCH_RETURN_IF_ERROR(db.Exec("DELETE FROM schema_version", what));
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement update,
        SqliteStatement::Prepare(db, "INSERT INTO schema_version(version) VALUES (?)", what));
    TRAJBENCH_RETURN_IF_ERROR(update.BindInt(1, version + 1).Run());
    TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  }
}

}  // namespace trajbench::store
