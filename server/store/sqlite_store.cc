#include "server/store/sqlite_store.h"

#include <chrono>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/store/sqlite_statement.h"
#include "server/store/sqlite_transaction.h"
#include "server/store/store_schema.h"
#include "server/store/store_token.h"

namespace trajbench::store {
namespace {

constexpr int kBusyTimeoutMs = 10000;
constexpr size_t kMaxIdleReaders = 16;
constexpr int64_t kDayMs = int64_t{24} * 3600 * 1000;

using Mode = SqliteTransaction::Mode;

// The submission columns every query reads, in the order ReadSubmission expects.
constexpr const char* kSubmissionColumns =
    "s.id, s.suite, s.user_id, u.name, s.kind, s.status, s.name, s.version, s.trained_on, "
    "s.parameter_count, s.plugin_sha256, s.plugin_path, s.config_json, s.metadata_json, "
    "s.failure_reason, s.created_unix_ms, s.started_unix_ms, s.finished_unix_ms, "
    "s.predict_ms_p50, s.predict_ms_p95";
constexpr int kSubmissionColumnCount = 20;

SubmissionStatus StatusFromName(const std::string& name) {
  if (name == "running") return SubmissionStatus::kRunning;
  if (name == "finished") return SubmissionStatus::kFinished;
  if (name == "failed") return SubmissionStatus::kFailed;
  return SubmissionStatus::kQueued;
}

Submission ReadSubmission(const SqliteStatement& row) {
  Submission s;
  s.id = row.ColumnInt(0);
  s.suite = row.ColumnText(1);
  s.user_id = row.ColumnInt(2);
  s.user = row.ColumnText(3);
  s.kind = row.ColumnText(4) == "remote" ? SubmissionKind::kRemote : SubmissionKind::kPlugin;
  s.status = StatusFromName(row.ColumnText(5));
  s.name = row.ColumnText(6);
  s.version = row.ColumnText(7);
  s.trained_on = row.ColumnText(8);
  s.parameter_count = row.ColumnInt(9);
  s.plugin_sha256 = row.ColumnText(10);
  s.plugin_path = row.ColumnText(11);
  s.config_json = row.ColumnText(12);
  s.metadata_json = row.ColumnText(13);
  s.failure_reason = row.ColumnText(14);
  s.created_unix_ms = row.ColumnInt(15);
  s.started_unix_ms = row.ColumnInt(16);
  s.finished_unix_ms = row.ColumnInt(17);
  return s;
}

MetricRow ReadMetric(const SqliteStatement& row, int first) {
  MetricRow metric;
  metric.scope = row.ColumnText(first);
  metric.metric = row.ColumnText(first + 1);
  metric.value = row.ColumnDouble(first + 2);
  metric.ci_low = row.ColumnOptional(first + 3);
  metric.ci_high = row.ColumnOptional(first + 4);
  return metric;
}

absl::Status CheckPage(int limit, int offset, std::string_view what) {
  if (limit < 0 || offset < 0) {
    return absl::InvalidArgumentError(absl::StrCat(std::string(what), ": limit ", limit,
                                                   " and offset ", offset, " must be >= 0"));
  }
  return absl::OkStatus();
}

// The submission `id` on `db` (inside the caller's transaction), NotFound when absent.
absl::StatusOr<Submission> LoadSubmission(SqliteDb& db, int64_t id, std::string_view what) {
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(db,
                               absl::StrCat("SELECT ", kSubmissionColumns,
                                            " FROM submissions s JOIN users u ON u.id = "
                                            "s.user_id WHERE s.id = ?"),
                               what));
  statement.BindInt(1, id);
  TRAJBENCH_ASSIGN_OR_RETURN(const bool found, statement.Step());
  if (!found) {
    return absl::NotFoundError(absl::StrCat(std::string(what), ": no submission ", id));
  }
  Submission submission = ReadSubmission(statement);
  return submission;
}

// The metric rows of `id` on `db`, ordered by scope and metric.
absl::StatusOr<std::vector<MetricRow>> LoadMetrics(SqliteStatement& statement, int64_t id) {
  statement.Reset();
  statement.BindInt(1, id);
  std::vector<MetricRow> rows;
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
    if (!row) break;
    rows.push_back(ReadMetric(statement, 0));
  }
  return rows;
}

constexpr const char* kMetricsOfSubmission =
    "SELECT scope, metric, value, ci_low, ci_high FROM metric_results WHERE submission_id = ? "
    "ORDER BY scope, metric";

int64_t NowUnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// ResourceExhausted when the user has reached one of `limits` at `now_unix_ms` (the message names
// the limit and the count).
absl::Status CheckLimits(SqliteDb& db, int64_t user_id, const std::string& user,
                         const SubmissionLimits& limits, int64_t now_unix_ms,
                         const std::string& what) {
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement today,
        SqliteStatement::Prepare(
            db, "SELECT COUNT(*) FROM submissions WHERE user_id = ? AND created_unix_ms > ?",
            what));
    today.BindInt(1, user_id).BindInt(2, now_unix_ms - kDayMs);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, today.Step());
    const int64_t count = row ? today.ColumnInt(0) : 0;
    if (count >= limits.max_per_day) {
      return absl::ResourceExhaustedError(
          absl::StrCat(what, ": user '", user, "' reached max_per_day: ", count,
                       " submissions in the last 24 h (limit ", limits.max_per_day, ")"));
    }
  }
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement active,
        SqliteStatement::Prepare(db,
                                 "SELECT COUNT(*) FROM submissions WHERE user_id = ? AND status "
                                 "IN ('queued', 'running')",
                                 what));
    active.BindInt(1, user_id);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, active.Step());
    const int64_t count = row ? active.ColumnInt(0) : 0;
    if (count >= limits.max_concurrent) {
      return absl::ResourceExhaustedError(
          absl::StrCat(what, ": user '", user, "' reached max_concurrent: ", count,
                       " submissions queued or running (limit ", limits.max_concurrent, ")"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

std::string SubmissionStatusName(SubmissionStatus status) {
  switch (status) {
    case SubmissionStatus::kQueued:
      return "queued";
    case SubmissionStatus::kRunning:
      return "running";
    case SubmissionStatus::kFinished:
      return "finished";
    case SubmissionStatus::kFailed:
      return "failed";
  }
  return "queued";
}

std::string SubmissionKindName(SubmissionKind kind) {
  return kind == SubmissionKind::kRemote ? "remote" : "plugin";
}

absl::StatusOr<std::unique_ptr<Store>> Store::Open(const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<SqliteStore> store, SqliteStore::OpenFile(path));
  return std::unique_ptr<Store>(std::move(store));
}

SqliteStore::SqliteStore(std::unique_ptr<SqliteDb> writer, int schema_version,
                         const std::string& path)
    : writer_(std::move(writer)),
      schema_version_(schema_version),
      readers_(path, kBusyTimeoutMs, kMaxIdleReaders) {}

absl::StatusOr<std::unique_ptr<SqliteStore>> SqliteStore::OpenFile(const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<SqliteDb> db, SqliteDb::Open(path, kBusyTimeoutMs));
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement journal,
        SqliteStatement::Prepare(*db, "PRAGMA journal_mode=WAL", "setting WAL journaling"));
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, journal.Step());
    if (!row || journal.ColumnText(0) != "wal") {
      return absl::FailedPreconditionError(
          absl::StrCat("the database ", path, " cannot use WAL journaling"));
    }
  }
  TRAJBENCH_RETURN_IF_ERROR(
      db->Exec("PRAGMA foreign_keys=ON; PRAGMA synchronous=NORMAL", "configuring the database"));
  TRAJBENCH_ASSIGN_OR_RETURN(const int version, ApplyMigrations(*db));
  return std::unique_ptr<SqliteStore>(new SqliteStore(std::move(db), version, path));
}

absl::StatusOr<RecoveryReport> SqliteStore::RecoverAfterRestart(int64_t now_unix_ms) {
  constexpr const char* kWhat = "recovering running submissions";
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, kWhat));
  RecoveryReport report;
  TRAJBENCH_RETURN_IF_ERROR(
      writer_->Exec("UPDATE submissions SET status = 'queued', started_unix_ms = 0 "
                    "WHERE status = 'running' AND kind = 'plugin'",
                    kWhat));
  report.requeued = writer_->changes();
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement fail,
      SqliteStatement::Prepare(
          *writer_,
          "UPDATE submissions SET status = 'failed', finished_unix_ms = ?, failure_reason = "
          "'the server stopped during the evaluation' WHERE status = 'running' AND kind = "
          "'remote'",
          kWhat));
  TRAJBENCH_RETURN_IF_ERROR(fail.BindInt(1, now_unix_ms).Run());
  report.failed = writer_->changes();
  TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  return report;
}

absl::StatusOr<std::string> SqliteStore::CreateToken(std::string_view user, std::string_view label,
                                                     int64_t now_unix_ms) {
  constexpr const char* kWhat = "creating a token";
  if (user.empty()) return absl::InvalidArgumentError("creating a token: the user name is empty");
  TRAJBENCH_ASSIGN_OR_RETURN(std::string token, NewTokenText());
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, kWhat));
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement add_user,
      SqliteStatement::Prepare(
          *writer_, "INSERT INTO users(name, created_unix_ms) VALUES (?, ?) ON CONFLICT DO NOTHING",
          kWhat));
  TRAJBENCH_RETURN_IF_ERROR(add_user.BindText(1, user).BindInt(2, now_unix_ms).Run());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement add_token,
      SqliteStatement::Prepare(*writer_,
                               "INSERT INTO tokens(user_id, sha256, label, created_unix_ms) "
                               "SELECT id, ?, ?, ? FROM users WHERE name = ?",
                               kWhat));
  TRAJBENCH_RETURN_IF_ERROR(add_token.BindText(1, TokenHash(token))
                                .BindText(2, label)
                                .BindInt(3, now_unix_ms)
                                .BindText(4, user)
                                .Run());
  TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  return token;
}

absl::Status SqliteStore::RevokeToken(int64_t token_id) {
  constexpr const char* kWhat = "revoking a token";
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, kWhat));
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement revoke,
      SqliteStatement::Prepare(*writer_, "UPDATE tokens SET revoked = 1 WHERE id = ?", kWhat));
  TRAJBENCH_RETURN_IF_ERROR(revoke.BindInt(1, token_id).Run());
  if (writer_->changes() == 0) {
    return absl::NotFoundError(absl::StrCat("revoking a token: no token ", token_id));
  }
  return transaction.Commit();
}

absl::StatusOr<std::vector<TokenInfo>> SqliteStore::ListTokens() {
  constexpr const char* kWhat = "listing tokens";
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT t.id, t.user_id, u.name, t.label, t.created_unix_ms, "
                               "t.revoked FROM tokens t JOIN users u ON u.id = t.user_id "
                               "ORDER BY t.id",
                               kWhat));
  std::vector<TokenInfo> tokens;
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
    if (!row) break;
    tokens.push_back(TokenInfo{statement.ColumnInt(0), statement.ColumnInt(1),
                               statement.ColumnText(2), statement.ColumnText(3),
                               statement.ColumnInt(4), statement.ColumnInt(5) != 0});
  }
  return tokens;
}

absl::StatusOr<TokenInfo> SqliteStore::Authenticate(std::string_view token) {
  constexpr const char* kWhat = "authenticating";
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT t.id, t.user_id, u.name, t.label, t.created_unix_ms, "
                               "t.revoked FROM tokens t JOIN users u ON u.id = t.user_id "
                               "WHERE t.sha256 = ?",
                               kWhat));
  statement.BindText(1, TokenHash(token));
  TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
  if (!row) return absl::NotFoundError("authenticating: unknown token");
  TokenInfo info{statement.ColumnInt(0),  statement.ColumnInt(1), statement.ColumnText(2),
                 statement.ColumnText(3), statement.ColumnInt(4), statement.ColumnInt(5) != 0};
  if (info.revoked) {
    return absl::PermissionDeniedError(absl::StrCat("authenticating: token ", info.token_id,
                                                    " of user '", info.user, "' was revoked"));
  }
  return info;
}

absl::Status SqliteStore::UpsertSuite(std::string_view name, std::string_view config_json) {
  constexpr const char* kWhat = "storing a suite";
  if (name.empty()) return absl::InvalidArgumentError("storing a suite: the name is empty");
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, kWhat));
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement upsert,
      SqliteStatement::Prepare(*writer_,
                               "INSERT INTO suites(name, config_json, updated_unix_ms) VALUES "
                               "(?1, ?2, ?3) ON CONFLICT(name) DO UPDATE SET config_json = ?2, "
                               "updated_unix_ms = ?3",
                               kWhat));
  TRAJBENCH_RETURN_IF_ERROR(
      upsert.BindText(1, name).BindText(2, config_json).BindInt(3, NowUnixMs()).Run());
  return transaction.Commit();
}

absl::StatusOr<int64_t> SqliteStore::CreateSubmission(const NewSubmission& submission,
                                                      const SubmissionLimits& limits,
                                                      int64_t now_unix_ms) {
  const std::string what = absl::StrCat("creating a submission to suite '", submission.suite, "'");
  if (submission.initial_status != SubmissionStatus::kQueued &&
      submission.initial_status != SubmissionStatus::kRunning) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": initial status ",
                                                   SubmissionStatusName(submission.initial_status),
                                                   " (must be queued or running)"));
  }
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, what));
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement suite,
        SqliteStatement::Prepare(*writer_, "SELECT 1 FROM suites WHERE name = ?", what));
    suite.BindText(1, submission.suite);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool known, suite.Step());
    if (!known) return absl::NotFoundError(absl::StrCat(what, ": unknown suite"));
  }
  std::string user;
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement user_row,
        SqliteStatement::Prepare(*writer_, "SELECT name FROM users WHERE id = ?", what));
    user_row.BindInt(1, submission.user_id);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool known, user_row.Step());
    if (!known) {
      return absl::NotFoundError(absl::StrCat(what, ": unknown user id ", submission.user_id));
    }
    user = user_row.ColumnText(0);
  }
  TRAJBENCH_RETURN_IF_ERROR(
      CheckLimits(*writer_, submission.user_id, user, limits, now_unix_ms, what));
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement insert,
      SqliteStatement::Prepare(
          *writer_,
          "INSERT INTO submissions(suite, user_id, kind, status, name, version, trained_on, "
          "parameter_count, plugin_sha256, plugin_path, config_json, metadata_json, "
          "created_unix_ms, started_unix_ms) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
          what));
  const bool running = submission.initial_status == SubmissionStatus::kRunning;
  TRAJBENCH_RETURN_IF_ERROR(insert.BindText(1, submission.suite)
                                .BindInt(2, submission.user_id)
                                .BindText(3, SubmissionKindName(submission.kind))
                                .BindText(4, SubmissionStatusName(submission.initial_status))
                                .BindText(5, submission.name)
                                .BindText(6, submission.version)
                                .BindText(7, submission.trained_on)
                                .BindInt(8, submission.parameter_count)
                                .BindText(9, submission.plugin_sha256)
                                .BindText(10, submission.plugin_path)
                                .BindText(11, submission.config_json)
                                .BindText(12, submission.metadata_json)
                                .BindInt(13, now_unix_ms)
                                .BindInt(14, running ? now_unix_ms : 0)
                                .Run());
  const int64_t id = writer_->last_insert_rowid();
  TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  return id;
}

absl::StatusOr<std::optional<Submission>> SqliteStore::ClaimNextQueued(int64_t now_unix_ms) {
  constexpr const char* kWhat = "claiming the next queued submission";
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, kWhat));
  int64_t id = 0;
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement next,
        SqliteStatement::Prepare(
            *writer_, "SELECT id FROM submissions WHERE status = 'queued' ORDER BY id LIMIT 1",
            kWhat));
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, next.Step());
    if (!row) return std::optional<Submission>();
    id = next.ColumnInt(0);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement claim,
      SqliteStatement::Prepare(
          *writer_, "UPDATE submissions SET status = 'running', started_unix_ms = ? WHERE id = ?",
          kWhat));
  TRAJBENCH_RETURN_IF_ERROR(claim.BindInt(1, now_unix_ms).BindInt(2, id).Run());
  TRAJBENCH_ASSIGN_OR_RETURN(Submission submission, LoadSubmission(*writer_, id, kWhat));
  TRAJBENCH_RETURN_IF_ERROR(transaction.Commit());
  return std::optional<Submission>(std::move(submission));
}

absl::Status SqliteStore::FinishSubmission(int64_t id, const SubmissionResults& results,
                                           int64_t now_unix_ms) {
  const std::string what = absl::StrCat("finishing submission ", id);
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, what));
  TRAJBENCH_ASSIGN_OR_RETURN(const Submission current, LoadSubmission(*writer_, id, what));
  if (current.status != SubmissionStatus::kRunning) {
    return absl::FailedPreconditionError(absl::StrCat(
        what, ": it is ", SubmissionStatusName(current.status), ", only running ones finish"));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement split,
      SqliteStatement::Prepare(*writer_,
                               "INSERT INTO split_results(submission_id, scope, subset, dataset, "
                               "scenes, failed_scenes, predict_ms_p50, predict_ms_p95, "
                               "wall_seconds) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                               what));
  for (const SplitSummary& row : results.splits) {
    split.Reset();
    TRAJBENCH_RETURN_IF_ERROR(split.BindInt(1, id)
                                  .BindText(2, row.scope)
                                  .BindText(3, row.subset)
                                  .BindText(4, row.dataset)
                                  .BindInt(5, row.scenes)
                                  .BindInt(6, row.failed_scenes)
                                  .BindDouble(7, row.predict_ms_p50)
                                  .BindDouble(8, row.predict_ms_p95)
                                  .BindDouble(9, row.wall_seconds)
                                  .Run());
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement metric,
      SqliteStatement::Prepare(*writer_,
                               "INSERT INTO metric_results(submission_id, scope, metric, value, "
                               "ci_low, ci_high) VALUES (?, ?, ?, ?, ?, ?)",
                               what));
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement ranked,
      SqliteStatement::Prepare(*writer_,
                               "INSERT INTO leaderboard_rows(suite, scope, metric, value, "
                               "submission_id) VALUES (?, ?, ?, ?, ?)",
                               what));
  for (const MetricRow& row : results.metrics) {
    if (!std::isnan(row.value)) {
      ranked.Reset();
      TRAJBENCH_RETURN_IF_ERROR(ranked.BindText(1, current.suite)
                                    .BindText(2, row.scope)
                                    .BindText(3, row.metric)
                                    .BindDouble(4, row.value)
                                    .BindInt(5, id)
                                    .Run());
    }
    metric.Reset();
    TRAJBENCH_RETURN_IF_ERROR(metric.BindInt(1, id)
                                  .BindText(2, row.scope)
                                  .BindText(3, row.metric)
                                  .BindDouble(4, row.value)
                                  .BindOptional(5, row.ci_low)
                                  .BindOptional(6, row.ci_high)
                                  .Run());
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement scene,
      SqliteStatement::Prepare(
          *writer_,
          "INSERT INTO scene_results(submission_id, scene_id, failed, "
          "failure_reason, predict_ms, metrics_json) VALUES (?, ?, ?, ?, ?, ?)",
          what));
  for (const SceneRow& row : results.scenes) {
    scene.Reset();
    TRAJBENCH_RETURN_IF_ERROR(scene.BindInt(1, id)
                                  .BindText(2, row.scene_id)
                                  .BindInt(3, row.failed ? 1 : 0)
                                  .BindText(4, row.failure_reason)
                                  .BindDouble(5, row.predict_ms)
                                  .BindText(6, row.metrics_json)
                                  .Run());
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement finish,
      SqliteStatement::Prepare(*writer_,
                               "UPDATE submissions SET status = 'finished', finished_unix_ms = ?, "
                               "predict_ms_p50 = ?, predict_ms_p95 = ? WHERE id = ?",
                               what));
  TRAJBENCH_RETURN_IF_ERROR(finish.BindInt(1, now_unix_ms)
                                .BindDouble(2, results.predict_ms_p50)
                                .BindDouble(3, results.predict_ms_p95)
                                .BindInt(4, id)
                                .Run());
  return transaction.Commit();
}

absl::Status SqliteStore::FailSubmission(int64_t id, std::string_view reason, int64_t now_unix_ms) {
  const std::string what = absl::StrCat("failing submission ", id);
  std::lock_guard<std::mutex> lock(writer_mutex_);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction transaction,
                             SqliteTransaction::Begin(*writer_, Mode::kWrite, what));
  TRAJBENCH_ASSIGN_OR_RETURN(const Submission current, LoadSubmission(*writer_, id, what));
  if (current.status != SubmissionStatus::kQueued && current.status != SubmissionStatus::kRunning) {
    return absl::FailedPreconditionError(
        absl::StrCat(what, ": it is already ", SubmissionStatusName(current.status)));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement fail,
      SqliteStatement::Prepare(*writer_,
                               "UPDATE submissions SET status = 'failed', failure_reason = ?, "
                               "finished_unix_ms = ? WHERE id = ?",
                               what));
  TRAJBENCH_RETURN_IF_ERROR(fail.BindText(1, reason).BindInt(2, now_unix_ms).BindInt(3, id).Run());
  return transaction.Commit();
}

absl::StatusOr<Submission> SqliteStore::GetSubmission(int64_t id) {
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  return LoadSubmission(reader.db(), id, "reading a submission");
}

absl::StatusOr<SubmissionPage> SqliteStore::ListSubmissions(const SubmissionFilter& filter) {
  constexpr const char* kWhat = "listing submissions";
  TRAJBENCH_RETURN_IF_ERROR(CheckPage(filter.limit, filter.offset, kWhat));
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction snapshot,
                             SqliteTransaction::Begin(reader.db(), Mode::kRead, kWhat));
  constexpr const char* kWhere =
      " FROM submissions s JOIN users u ON u.id = s.user_id WHERE (?1 = '' OR s.suite = ?1) AND "
      "(?2 = '' OR u.name = ?2) AND (?3 = '' OR s.status = ?3)";
  const std::string status =
      filter.status.has_value() ? SubmissionStatusName(*filter.status) : std::string();
  SubmissionPage page;
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement count,
        SqliteStatement::Prepare(reader.db(), absl::StrCat("SELECT COUNT(*)", kWhere), kWhat));
    count.BindText(1, filter.suite).BindText(2, filter.user).BindText(3, status);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, count.Step());
    page.total = row ? count.ColumnInt(0) : 0;
  }
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement rows,
      SqliteStatement::Prepare(reader.db(),
                               absl::StrCat("SELECT ", kSubmissionColumns, kWhere,
                                            " ORDER BY s.id DESC LIMIT ?4 OFFSET ?5"),
                               kWhat));
  rows.BindText(1, filter.suite)
      .BindText(2, filter.user)
      .BindText(3, status)
      .BindInt(4, filter.limit)
      .BindInt(5, filter.offset);
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, rows.Step());
    if (!row) break;
    page.submissions.push_back(ReadSubmission(rows));
  }
  TRAJBENCH_RETURN_IF_ERROR(snapshot.Commit());
  return page;
}

absl::StatusOr<int64_t> SqliteStore::QueuePosition(int64_t id) {
  constexpr const char* kWhat = "reading a queue position";
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(
          reader.db(), "SELECT COUNT(*) FROM submissions WHERE status = 'queued' AND id < ?",
          kWhat));
  statement.BindInt(1, id);
  TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
  return row ? statement.ColumnInt(0) : 0;
}

absl::Status SqliteStore::CheckSubmissionLimits(int64_t user_id, const SubmissionLimits& limits,
                                                int64_t now_unix_ms) {
  const std::string what = absl::StrCat("checking the limits of user id ", user_id);
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement user_row,
      SqliteStatement::Prepare(reader.db(), "SELECT name FROM users WHERE id = ?", what));
  user_row.BindInt(1, user_id);
  TRAJBENCH_ASSIGN_OR_RETURN(const bool known, user_row.Step());
  if (!known) return absl::NotFoundError(absl::StrCat(what, ": unknown user"));
  const std::string user = user_row.ColumnText(0);
  return CheckLimits(reader.db(), user_id, user, limits, now_unix_ms, what);
}

absl::StatusOr<int64_t> SqliteStore::CountSubmissionsOfPlugin(std::string_view sha256) {
  const std::string what = absl::StrCat("counting the submissions of plugin ", std::string(sha256));
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT COUNT(*) FROM submissions WHERE plugin_sha256 = ?", what));
  statement.BindText(1, sha256);
  TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
  return row ? statement.ColumnInt(0) : 0;
}

absl::StatusOr<std::vector<SplitSummary>> SqliteStore::GetSplits(int64_t id) {
  constexpr const char* kWhat = "reading split results";
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT r.scope, r.subset, r.dataset, r.scenes, r.failed_scenes, "
                               "r.predict_ms_p50, r.predict_ms_p95, r.wall_seconds FROM "
                               "split_results r JOIN submissions s ON s.id = r.submission_id "
                               "WHERE r.submission_id = ? AND s.status = 'finished' ORDER BY "
                               "r.scope, r.subset",
                               kWhat));
  statement.BindInt(1, id);
  std::vector<SplitSummary> splits;
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
    if (!row) break;
    splits.push_back(SplitSummary{statement.ColumnText(0), statement.ColumnText(1),
                                  statement.ColumnText(2), statement.ColumnInt(3),
                                  statement.ColumnInt(4), statement.ColumnDouble(5),
                                  statement.ColumnDouble(6), statement.ColumnDouble(7)});
  }
  return splits;
}

absl::StatusOr<std::vector<MetricRow>> SqliteStore::GetMetrics(int64_t id) {
  constexpr const char* kWhat = "reading metric results";
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT m.scope, m.metric, m.value, m.ci_low, m.ci_high FROM "
                               "metric_results m JOIN submissions s ON s.id = m.submission_id "
                               "WHERE m.submission_id = ? AND s.status = 'finished' ORDER BY "
                               "m.scope, m.metric",
                               kWhat));
  return LoadMetrics(statement, id);
}

absl::StatusOr<std::vector<SceneRow>> SqliteStore::GetScenes(int64_t id, int limit, int offset) {
  constexpr const char* kWhat = "reading scene results";
  TRAJBENCH_RETURN_IF_ERROR(CheckPage(limit, offset, kWhat));
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement statement,
      SqliteStatement::Prepare(reader.db(),
                               "SELECT r.scene_id, r.failed, r.failure_reason, r.predict_ms, "
                               "r.metrics_json FROM scene_results r JOIN submissions s ON s.id = "
                               "r.submission_id WHERE r.submission_id = ? AND s.status = "
                               "'finished' ORDER BY r.scene_id LIMIT ? OFFSET ?",
                               kWhat));
  statement.BindInt(1, id).BindInt(2, limit).BindInt(3, offset);
  std::vector<SceneRow> scenes;
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, statement.Step());
    if (!row) break;
    scenes.push_back(SceneRow{statement.ColumnText(0), statement.ColumnInt(1) != 0,
                              statement.ColumnText(2), statement.ColumnDouble(3),
                              statement.ColumnText(4)});
  }
  return scenes;
}

absl::StatusOr<LeaderboardPage> SqliteStore::Leaderboard(const LeaderboardQuery& query) {
  const std::string what = absl::StrCat("reading the leaderboard of suite '", query.suite, "'");
  TRAJBENCH_RETURN_IF_ERROR(CheckPage(query.limit, query.offset, what));
  TRAJBENCH_ASSIGN_OR_RETURN(ReaderPool::Lease reader, readers_.Acquire());
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteTransaction snapshot,
                             SqliteTransaction::Begin(reader.db(), Mode::kRead, what));
  // leaderboard_rows holds finished submissions only (FinishSubmission writes them): the total
  // and the page (with its offset) are range scans of its key; only the page's rows are joined.
  LeaderboardPage page;
  {
    TRAJBENCH_ASSIGN_OR_RETURN(
        SqliteStatement count,
        SqliteStatement::Prepare(reader.db(),
                                 "SELECT COUNT(*) FROM leaderboard_rows WHERE suite = ?1 AND "
                                 "scope = ?2 AND metric = ?3",
                                 what));
    count.BindText(1, query.suite).BindText(2, query.scope).BindText(3, query.metric);
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, count.Step());
    page.total = row ? count.ColumnInt(0) : 0;
  }
  const std::string direction = query.ascending ? "ASC" : "DESC";
  TRAJBENCH_ASSIGN_OR_RETURN(
      SqliteStatement rows,
      SqliteStatement::Prepare(
          reader.db(),
          absl::StrCat("SELECT ", kSubmissionColumns,
                       ", r.value FROM (SELECT submission_id, value FROM leaderboard_rows WHERE "
                       "suite = ?1 AND scope = ?2 AND metric = ?3 ORDER BY value ",
                       direction,
                       ", submission_id ASC LIMIT ?4 OFFSET ?5) r JOIN submissions s ON s.id = "
                       "r.submission_id JOIN users u ON u.id = s.user_id ORDER BY r.value ",
                       direction, ", r.submission_id ASC"),
          what));
  rows.BindText(1, query.suite)
      .BindText(2, query.scope)
      .BindText(3, query.metric)
      .BindInt(4, query.limit)
      .BindInt(5, query.offset);
  TRAJBENCH_ASSIGN_OR_RETURN(SqliteStatement metrics,
                             SqliteStatement::Prepare(reader.db(), kMetricsOfSubmission, what));
  for (;;) {
    TRAJBENCH_ASSIGN_OR_RETURN(const bool row, rows.Step());
    if (!row) break;
    LeaderboardEntry entry;
    entry.submission = ReadSubmission(rows);
    entry.predict_ms_p50 = rows.ColumnDouble(18);
    entry.predict_ms_p95 = rows.ColumnDouble(19);
    entry.ranked_value = rows.ColumnDouble(kSubmissionColumnCount);
    TRAJBENCH_ASSIGN_OR_RETURN(entry.metrics, LoadMetrics(metrics, entry.submission.id));
    page.entries.push_back(std::move(entry));
  }
  TRAJBENCH_RETURN_IF_ERROR(snapshot.Commit());
  return page;
}

}  // namespace trajbench::store
