// Store: the benchmark's durable state in one SQLite database — users and their tokens, suites,
// submissions with their life cycle, aggregate results with intervals, and the ID split's
// per-scene rows.
//
// Durability and concurrency:
// - Open creates or migrates the schema (a `schema_version` table; migrations run in order, each
//   in its own transaction), and sets WAL journaling, foreign keys and a busy timeout. After a
//   crash of the process (kill -9) at any moment every committed transaction is kept and the
//   database passes `PRAGMA integrity_check`.
// - Every state change is one transaction. FinishSubmission writes the results and flips the
//   status in the same transaction, so a reader sees either no results and a running submission or
//   all results and a finished one.
// - Writes are serialised on one connection; reads use their own connections (WAL: readers never
//   block the writer and see a committed snapshot). Every method is safe to call from any thread.
//
// Tokens: CreateToken returns the token text once ("tb_" + 64 hex digits from the system's
// random source); only its SHA-256 is stored. Authenticate: unknown token NotFound ->
// UNAUTHENTICATED at the service; revoked token PermissionDenied.
//
// Errors: absl::Status naming the operation and the SQLite message; NotFound for an unknown id /
// user / suite; ResourceExhausted from CreateSubmission when a limit is reached (the message names
// the limit and the count).
#ifndef TRAJBENCH_SERVER_STORE_STORE_H_
#define TRAJBENCH_SERVER_STORE_STORE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::store {

enum class SubmissionStatus { kQueued, kRunning, kFinished, kFailed };
enum class SubmissionKind { kPlugin, kRemote };

// "queued", "running", "finished", "failed"; "plugin", "remote".
std::string SubmissionStatusName(SubmissionStatus status);
std::string SubmissionKindName(SubmissionKind kind);

struct TokenInfo {
  int64_t token_id = 0;
  int64_t user_id = 0;
  std::string user;
  std::string label;
  int64_t created_unix_ms = 0;
  bool revoked = false;
};

struct NewSubmission {
  std::string suite;
  int64_t user_id = 0;
  SubmissionKind kind = SubmissionKind::kPlugin;
  std::string name;
  std::string version;
  std::string trained_on;
  int64_t parameter_count = 0;
  std::string plugin_sha256;  // plugin submissions
  std::string plugin_path;    // where the server keeps the library (plugin submissions)
  std::string config_json;
  std::string metadata_json;
  SubmissionStatus initial_status = SubmissionStatus::kQueued;  // remote: kRunning
};

struct Submission {
  int64_t id = 0;
  std::string suite;
  int64_t user_id = 0;
  std::string user;
  SubmissionKind kind = SubmissionKind::kPlugin;
  SubmissionStatus status = SubmissionStatus::kQueued;
  std::string name;
  std::string version;
  std::string trained_on;
  int64_t parameter_count = 0;
  std::string plugin_sha256;
  std::string plugin_path;
  std::string config_json;
  std::string metadata_json;
  std::string failure_reason;
  int64_t created_unix_ms = 0;
  int64_t started_unix_ms = 0;   // 0 until running
  int64_t finished_unix_ms = 0;  // 0 until finished or failed
};

// One aggregate value (a NaN value is stored as NULL and read back as NaN; a NaN interval bound is
// read back as absent). scope: "id", "ood", "delta" (ood - id) or "delta_percent"; metric: the
// metric name, prefixed with "<subset>." for subsets other than all (e.g. "r20p.realism_meta").
struct MetricRow {
  std::string scope;
  std::string metric;
  double value = 0.0;
  std::optional<double> ci_low;  // 95 % bootstrap interval, where computed
  std::optional<double> ci_high;
};

// One evaluated split: scope "id" / "ood", subset "all" / "r20p" / "c500".
struct SplitSummary {
  std::string scope;
  std::string subset;
  std::string dataset;  // the suite's split name, e.g. "wo-val"
  int64_t scenes = 0;
  int64_t failed_scenes = 0;
  double predict_ms_p50 = 0.0;
  double predict_ms_p95 = 0.0;
  double wall_seconds = 0.0;
};

// One scene of the ID split (subset all): its metric values as a JSON object {"minADE6": 1.2}.
struct SceneRow {
  std::string scene_id;
  bool failed = false;
  std::string failure_reason;
  double predict_ms = 0.0;
  std::string metrics_json;
};

struct SubmissionResults {
  std::vector<SplitSummary> splits;
  std::vector<MetricRow> metrics;
  std::vector<SceneRow> scenes;
  double predict_ms_p50 = 0.0;  // over every split's scenes
  double predict_ms_p95 = 0.0;
};

struct SubmissionFilter {
  std::string suite;                       // empty: any
  std::string user;                        // empty: any
  std::optional<SubmissionStatus> status;  // none: any
  int limit = 50;
  int offset = 0;
};

struct SubmissionPage {
  std::vector<Submission> submissions;  // newest first
  int64_t total = 0;                    // matching the filter, ignoring limit / offset
};

// Per-user limits checked (and the submission inserted) in one transaction.
struct SubmissionLimits {
  int max_per_day = 20;    // submissions created in the last 24 h (every status, every kind)
  int max_concurrent = 2;  // queued + running
};

struct LeaderboardQuery {
  std::string suite;
  std::string scope = "ood";  // ranking value: MetricRow (scope, metric)
  std::string metric;
  bool ascending = true;
  int limit = 50;
  int offset = 0;
};

struct LeaderboardEntry {
  Submission submission;
  double ranked_value = 0.0;
  std::vector<MetricRow> metrics;  // every row of the submission
  double predict_ms_p50 = 0.0;
  double predict_ms_p95 = 0.0;
};

// Finished submissions of the suite that have the ranking row with a value (NaN: none), best
// first (ties: older first, i.e. the smaller id).
struct LeaderboardPage {
  std::vector<LeaderboardEntry> entries;
  int64_t total = 0;
};

struct RecoveryReport {
  int64_t requeued = 0;  // running plugin submissions put back in the queue
  int64_t failed = 0;    // running remote submissions marked failed (their client is gone)
};

class Store {
 public:
  // Opens (creating when absent) and migrates the database at `path`.
  static absl::StatusOr<std::unique_ptr<Store>> Open(const std::string& path);
  virtual ~Store() = default;

  virtual int schema_version() const = 0;

  // After a restart: running plugin submissions -> queued (started time cleared), running remote
  // submissions -> failed with reason "the server stopped during the evaluation".
  virtual absl::StatusOr<RecoveryReport> RecoverAfterRestart(int64_t now_unix_ms) = 0;

  // Users and tokens. CreateToken creates the user when absent.
  virtual absl::StatusOr<std::string> CreateToken(std::string_view user, std::string_view label,
                                                  int64_t now_unix_ms) = 0;
  virtual absl::Status RevokeToken(int64_t token_id) = 0;
  virtual absl::StatusOr<std::vector<TokenInfo>> ListTokens() = 0;
  virtual absl::StatusOr<TokenInfo> Authenticate(std::string_view token) = 0;

  // Suites: the server's configuration, kept so that submissions reference a known suite.
  virtual absl::Status UpsertSuite(std::string_view name, std::string_view config_json) = 0;

  // Submissions.
  virtual absl::StatusOr<int64_t> CreateSubmission(const NewSubmission& submission,
                                                   const SubmissionLimits& limits,
                                                   int64_t now_unix_ms) = 0;
  // The oldest queued submission, marked running; none when the queue is empty.
  virtual absl::StatusOr<std::optional<Submission>> ClaimNextQueued(int64_t now_unix_ms) = 0;
  // Running -> finished with its results, in one transaction (FailedPrecondition unless running).
  virtual absl::Status FinishSubmission(int64_t id, const SubmissionResults& results,
                                        int64_t now_unix_ms) = 0;
  // Queued or running -> failed (FailedPrecondition when already finished or failed).
  virtual absl::Status FailSubmission(int64_t id, std::string_view reason, int64_t now_unix_ms) = 0;
  virtual absl::StatusOr<Submission> GetSubmission(int64_t id) = 0;
  virtual absl::StatusOr<SubmissionPage> ListSubmissions(const SubmissionFilter& filter) = 0;
  // Queued submissions created before `id` (its place in the queue).
  virtual absl::StatusOr<int64_t> QueuePosition(int64_t id) = 0;
  // The limit check of CreateSubmission on its own, for refusing an upload before it is received
  // (CreateSubmission checks again when it inserts): OK, ResourceExhausted naming the limit and
  // the count, or NotFound for an unknown user.
  virtual absl::Status CheckSubmissionLimits(int64_t user_id, const SubmissionLimits& limits,
                                             int64_t now_unix_ms) = 0;
  // Submissions of every status whose plugin_sha256 is `sha256` (the ones that keep its library).
  virtual absl::StatusOr<int64_t> CountSubmissionsOfPlugin(std::string_view sha256) = 0;

  // Results of a finished submission (empty for others).
  virtual absl::StatusOr<std::vector<SplitSummary>> GetSplits(int64_t id) = 0;
  virtual absl::StatusOr<std::vector<MetricRow>> GetMetrics(int64_t id) = 0;
  virtual absl::StatusOr<std::vector<SceneRow>> GetScenes(int64_t id, int limit, int offset) = 0;

  virtual absl::StatusOr<LeaderboardPage> Leaderboard(const LeaderboardQuery& query) = 0;
};

}  // namespace trajbench::store

#endif  // TRAJBENCH_SERVER_STORE_STORE_H_
