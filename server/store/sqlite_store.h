// SqliteStore: the Store (store.h) on one SQLite database file — a writer connection behind a
// mutex for every state change (one BEGIN IMMEDIATE transaction each) and a ReaderPool for the
// queries (each query's statements share one read snapshot).
#ifndef TRAJBENCH_SERVER_STORE_SQLITE_STORE_H_
#define TRAJBENCH_SERVER_STORE_SQLITE_STORE_H_

#include <memory>
#include <mutex>
#include <string>

#include "server/store/reader_pool.h"
#include "server/store/sqlite_db.h"
#include "server/store/store.h"

namespace trajbench::store {

class SqliteStore final : public Store {
 public:
  // Opens the writer connection, sets the PRAGMAs (WAL, foreign keys, synchronous NORMAL) and
  // applies the migrations.
  static absl::StatusOr<std::unique_ptr<SqliteStore>> OpenFile(const std::string& path);

  int schema_version() const override { return schema_version_; }
  absl::StatusOr<RecoveryReport> RecoverAfterRestart(int64_t now_unix_ms) override;
  absl::StatusOr<std::string> CreateToken(std::string_view user, std::string_view label,
                                          int64_t now_unix_ms) override;
  absl::Status RevokeToken(int64_t token_id) override;
  absl::StatusOr<std::vector<TokenInfo>> ListTokens() override;
  absl::StatusOr<TokenInfo> Authenticate(std::string_view token) override;
  absl::Status UpsertSuite(std::string_view name, std::string_view config_json) override;
  absl::StatusOr<int64_t> CreateSubmission(const NewSubmission& submission,
                                           const SubmissionLimits& limits,
                                           int64_t now_unix_ms) override;
  absl::StatusOr<std::optional<Submission>> ClaimNextQueued(int64_t now_unix_ms) override;
  absl::Status FinishSubmission(int64_t id, const SubmissionResults& results,
                                int64_t now_unix_ms) override;
  absl::Status FailSubmission(int64_t id, std::string_view reason, int64_t now_unix_ms) override;
  absl::StatusOr<Submission> GetSubmission(int64_t id) override;
  absl::StatusOr<SubmissionPage> ListSubmissions(const SubmissionFilter& filter) override;
  absl::StatusOr<int64_t> QueuePosition(int64_t id) override;
  absl::Status CheckSubmissionLimits(int64_t user_id, const SubmissionLimits& limits,
                                     int64_t now_unix_ms) override;
  absl::StatusOr<int64_t> CountSubmissionsOfPlugin(std::string_view sha256) override;
  absl::StatusOr<std::vector<SplitSummary>> GetSplits(int64_t id) override;
  absl::StatusOr<std::vector<MetricRow>> GetMetrics(int64_t id) override;
  absl::StatusOr<std::vector<SceneRow>> GetScenes(int64_t id, int limit, int offset) override;
  absl::StatusOr<LeaderboardPage> Leaderboard(const LeaderboardQuery& query) override;

 private:
  SqliteStore(std::unique_ptr<SqliteDb> writer, int schema_version, const std::string& path);

  std::mutex writer_mutex_;
  std::unique_ptr<SqliteDb> writer_;
  int schema_version_;
  ReaderPool readers_;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_SQLITE_STORE_H_
