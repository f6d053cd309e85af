#include "server/store/store.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/unit/store/store_fixtures.h"

namespace trajbench::store {
namespace {

using ::testing::HasSubstr;
using testing::kNow;
using testing::kSuite;
using testing::OpenWithUser;
using testing::PluginSubmission;
using testing::ResultsWithMetrics;
using testing::UniqueDbPath;

// Runs `sql` on its own connection to `path` and returns the first column of the first row.
std::string QueryText(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  std::string text;
  if (sqlite3_step(statement) == SQLITE_ROW && sqlite3_column_text(statement, 0) != nullptr) {
    text = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return text;
}

void ExecSql(const std::string& path, const std::string& sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
}

std::string FileBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

TEST(StoreSchemaTest, FreshDatabaseIsAtVersionOneInWalMode) {
  const std::string path = UniqueDbPath("db");
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
  ASSERT_TRUE(store.ok()) << store.status();
  EXPECT_EQ((*store)->schema_version(), 1);
  EXPECT_EQ(QueryText(path, "SELECT version FROM schema_version"), "1");
  EXPECT_EQ(QueryText(path, "SELECT COUNT(*) FROM schema_version"), "1");
  EXPECT_EQ(QueryText(path, "PRAGMA journal_mode"), "wal");
}

TEST(StoreSchemaTest, ReopeningKeepsDataAndVersion) {
  const std::string path = UniqueDbPath("db");
  int64_t user = 0;
  int64_t id = 0;
  {
    std::unique_ptr<Store> store = OpenWithUser(path, &user);
    ASSERT_NE(store, nullptr);
    absl::StatusOr<int64_t> created =
        store->CreateSubmission(PluginSubmission(user, "cv"), SubmissionLimits{}, kNow);
    ASSERT_TRUE(created.ok()) << created.status();
    id = *created;
  }
  absl::StatusOr<std::unique_ptr<Store>> reopened = Store::Open(path);
  ASSERT_TRUE(reopened.ok()) << reopened.status();
  EXPECT_EQ((*reopened)->schema_version(), 1);
  EXPECT_EQ(QueryText(path, "SELECT COUNT(*) FROM schema_version"), "1");
  absl::StatusOr<Submission> submission = (*reopened)->GetSubmission(id);
  ASSERT_TRUE(submission.ok()) << submission.status();
  EXPECT_EQ(submission->name, "cv");
  EXPECT_EQ(submission->user, "alice");
  EXPECT_EQ(submission->status, SubmissionStatus::kQueued);
}

TEST(StoreSchemaTest, NewerDatabaseIsRefusedNamingBothVersions) {
  const std::string path = UniqueDbPath("db");
  { ASSERT_TRUE(Store::Open(path).ok()); }
  ExecSql(path, "UPDATE schema_version SET version = 7");
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
  ASSERT_EQ(store.status().code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_THAT(store.status().message(), HasSubstr("version 7"));
  EXPECT_THAT(store.status().message(), HasSubstr("(1)"));
}

TEST(StoreSchemaTest, AFileThatIsNotADatabaseIsRefused) {
  const std::string path = UniqueDbPath("db");
  std::ofstream(path) << std::string(4096, 'x');
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
  EXPECT_FALSE(store.ok());
  EXPECT_THAT(store.status().message(), HasSubstr(path));
}

TEST(StoreTokenTest, CreateAuthenticateRevoke) {
  const std::string path = UniqueDbPath("db");
  absl::StatusOr<std::unique_ptr<Store>> opened = Store::Open(path);
  ASSERT_TRUE(opened.ok());
  Store& store = **opened;
  absl::StatusOr<std::string> token = store.CreateToken("bob", "ci", kNow);
  ASSERT_TRUE(token.ok()) << token.status();
  // "tb_" + 64 hex digits.
  ASSERT_EQ(token->size(), 67u);
  EXPECT_EQ(token->substr(0, 3), "tb_");
  EXPECT_EQ(token->find_first_not_of("0123456789abcdef", 3), std::string::npos);

  absl::StatusOr<TokenInfo> info = store.Authenticate(*token);
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_EQ(info->user, "bob");
  EXPECT_EQ(info->label, "ci");
  EXPECT_EQ(info->created_unix_ms, kNow);
  EXPECT_FALSE(info->revoked);

  // A second token of the same user shares the user row.
  absl::StatusOr<std::string> second = store.CreateToken("bob", "laptop", kNow + 1);
  ASSERT_TRUE(second.ok());
  EXPECT_NE(*second, *token);
  absl::StatusOr<TokenInfo> second_info = store.Authenticate(*second);
  ASSERT_TRUE(second_info.ok());
  EXPECT_EQ(second_info->user_id, info->user_id);

  std::string wrong = *token;
  wrong.back() = wrong.back() == '0' ? '1' : '0';
  EXPECT_EQ(store.Authenticate(wrong).status().code(), absl::StatusCode::kNotFound);
  EXPECT_EQ(store.Authenticate("").status().code(), absl::StatusCode::kNotFound);

  ASSERT_TRUE(store.RevokeToken(info->token_id).ok());
  const absl::Status revoked = store.Authenticate(*token).status();
  EXPECT_EQ(revoked.code(), absl::StatusCode::kPermissionDenied);
  EXPECT_THAT(revoked.message(), ::testing::Not(HasSubstr(*token)));
  EXPECT_TRUE(store.Authenticate(*second).ok());
  EXPECT_EQ(store.RevokeToken(999).code(), absl::StatusCode::kNotFound);

  absl::StatusOr<std::vector<TokenInfo>> tokens = store.ListTokens();
  ASSERT_TRUE(tokens.ok());
  ASSERT_EQ(tokens->size(), 2u);
  EXPECT_TRUE((*tokens)[0].revoked);
  EXPECT_FALSE((*tokens)[1].revoked);
  EXPECT_EQ((*tokens)[1].label, "laptop");
}

TEST(StoreTokenTest, OnlyTheHashIsStored) {
  const std::string path = UniqueDbPath("db");
  std::string token;
  {
    absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
    ASSERT_TRUE(store.ok());
    absl::StatusOr<std::string> created = (*store)->CreateToken("carol", "x", kNow);
    ASSERT_TRUE(created.ok());
    token = *created;
  }
  // Closing the last connection checkpoints the WAL into the main file; read every file anyway.
  const std::string bytes = FileBytes(path) + FileBytes(path + "-wal") + FileBytes(path + "-shm");
  ASSERT_FALSE(bytes.empty());
  EXPECT_EQ(bytes.find(token.substr(3)), std::string::npos);
  const std::string stored = QueryText(path, "SELECT sha256 FROM tokens");
  EXPECT_EQ(stored.size(), 64u);
  EXPECT_EQ(stored.find(token.substr(3)), std::string::npos);
}

TEST(StoreLimitsTest, ConcurrentLimitAndAFinishedSubmissionFreesASlot) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{/*max_per_day=*/100, /*max_concurrent=*/2};
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow).ok());
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "b"), limits, kNow + 1).ok());
  const absl::Status third =
      store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + 2).status();
  EXPECT_EQ(third.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(third.message(), HasSubstr("max_concurrent"));
  EXPECT_THAT(third.message(), HasSubstr("limit 2"));

  absl::StatusOr<std::optional<Submission>> claimed = store->ClaimNextQueued(kNow + 3);
  ASSERT_TRUE(claimed.ok() && claimed->has_value());
  // Running still counts.
  EXPECT_EQ(store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + 4).status().code(),
            absl::StatusCode::kResourceExhausted);
  ASSERT_TRUE(store->FinishSubmission((*claimed)->id, ResultsWithMetrics(1), kNow + 5).ok());
  EXPECT_TRUE(store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + 6).ok());
}

TEST(StoreLimitsTest, PerDayLimitCountsTheLast24Hours) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{/*max_per_day=*/2, /*max_concurrent=*/10};
  absl::StatusOr<int64_t> first =
      store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow);
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(store->FailSubmission(*first, "broken", kNow + 1).ok());
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "b"), limits, kNow + 2).ok());
  // A failed one counts too: 2 in the last 24 h.
  const absl::Status third =
      store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + 3).status();
  EXPECT_EQ(third.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(third.message(), HasSubstr("max_per_day"));
  // 24 h after the first one only the second is inside the window.
  constexpr int64_t kDay = 24 * 3600 * 1000;
  EXPECT_TRUE(store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + kDay).ok());
}

TEST(StoreLimitsTest, UnknownSuiteOrUserIsNotFound) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  EXPECT_EQ(store->CreateSubmission(PluginSubmission(user, "a", "nope"), {}, kNow).status().code(),
            absl::StatusCode::kNotFound);
  EXPECT_EQ(store->CreateSubmission(PluginSubmission(user + 100, "a"), {}, kNow).status().code(),
            absl::StatusCode::kNotFound);
}

// CheckSubmissionLimits answers as CreateSubmission would, without inserting: with limits
// {per day 3, concurrent 1} one queued submission blocks the next (concurrent 1 of 1), and once it
// failed the same check passes (1 of 3 today, 0 active); nothing was inserted by the checks.
TEST(StoreLimitsTest, CheckSubmissionLimitsAloneMatchesCreate) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{/*max_per_day=*/3, /*max_concurrent=*/1};
  EXPECT_TRUE(store->CheckSubmissionLimits(user, limits, kNow).ok());
  absl::StatusOr<int64_t> first =
      store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow);
  ASSERT_TRUE(first.ok());
  const absl::Status blocked = store->CheckSubmissionLimits(user, limits, kNow + 1);
  EXPECT_EQ(blocked.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(blocked.message(), HasSubstr("max_concurrent"));
  ASSERT_TRUE(store->FailSubmission(*first, "broken", kNow + 2).ok());
  EXPECT_TRUE(store->CheckSubmissionLimits(user, limits, kNow + 3).ok());
  const SubmissionLimits one_a_day{/*max_per_day=*/1, /*max_concurrent=*/1};
  EXPECT_THAT(store->CheckSubmissionLimits(user, one_a_day, kNow + 4).message(),
              HasSubstr("max_per_day"));
  EXPECT_EQ(store->CheckSubmissionLimits(user + 100, limits, kNow).code(),
            absl::StatusCode::kNotFound);
  absl::StatusOr<SubmissionPage> page = store->ListSubmissions({});
  ASSERT_TRUE(page.ok()) << page.status();
  EXPECT_EQ(page->total, 1);
}

// CountSubmissionsOfPlugin counts every status: two submissions of library "a..a" (one failed),
// one of "b..b", none of "c..c".
TEST(StoreLimitsTest, CountSubmissionsOfPluginCountsEveryStatus) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{/*max_per_day=*/10, /*max_concurrent=*/10};
  absl::StatusOr<int64_t> first =
      store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow);
  ASSERT_TRUE(first.ok());
  ASSERT_TRUE(store->FailSubmission(*first, "broken", kNow + 1).ok());
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "b"), limits, kNow + 2).ok());
  NewSubmission other = PluginSubmission(user, "c");
  other.plugin_sha256 = std::string(64, 'b');
  ASSERT_TRUE(store->CreateSubmission(other, limits, kNow + 3).ok());
  EXPECT_EQ(store->CountSubmissionsOfPlugin(std::string(64, 'a')).value_or(-1), 2);
  EXPECT_EQ(store->CountSubmissionsOfPlugin(std::string(64, 'b')).value_or(-1), 1);
  EXPECT_EQ(store->CountSubmissionsOfPlugin(std::string(64, 'c')).value_or(-1), 0);
}

TEST(StoreLifeCycleTest, QueueOldestFirstFinishAndFail) {
  int64_t user = 0;
  const std::string path = UniqueDbPath("db");
  std::unique_ptr<Store> store = OpenWithUser(path, &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{100, 100};
  const int64_t a = *store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow);
  const int64_t b = *store->CreateSubmission(PluginSubmission(user, "b"), limits, kNow + 1);
  const int64_t c = *store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow + 2);
  EXPECT_EQ(*store->QueuePosition(a), 0);
  EXPECT_EQ(*store->QueuePosition(c), 2);

  absl::StatusOr<std::optional<Submission>> first = store->ClaimNextQueued(kNow + 10);
  ASSERT_TRUE(first.ok() && first->has_value());
  EXPECT_EQ((*first)->id, a);
  EXPECT_EQ((*first)->status, SubmissionStatus::kRunning);
  EXPECT_EQ((*first)->started_unix_ms, kNow + 10);
  EXPECT_EQ(*store->QueuePosition(c), 1);

  // Nothing is visible before the finish.
  EXPECT_TRUE(store->GetMetrics(a)->empty());
  SubmissionResults results = ResultsWithMetrics(3);
  results.metrics[1].ci_low = 0.5;
  results.metrics[1].ci_high = 1.5;
  results.metrics[2].value = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(store->FinishSubmission(a, results, kNow + 20).ok());
  absl::StatusOr<Submission> finished = store->GetSubmission(a);
  ASSERT_TRUE(finished.ok());
  EXPECT_EQ(finished->status, SubmissionStatus::kFinished);
  EXPECT_EQ(finished->finished_unix_ms, kNow + 20);
  absl::StatusOr<std::vector<MetricRow>> metrics = store->GetMetrics(a);
  ASSERT_TRUE(metrics.ok());
  ASSERT_EQ(metrics->size(), 3u);
  EXPECT_EQ((*metrics)[0].metric, "m0");
  EXPECT_EQ((*metrics)[0].value, 0.0);
  EXPECT_FALSE((*metrics)[0].ci_low.has_value());
  EXPECT_EQ((*metrics)[1].ci_low, 0.5);
  EXPECT_EQ((*metrics)[1].ci_high, 1.5);
  // NaN is stored as NULL and read back as NaN.
  EXPECT_TRUE(std::isnan((*metrics)[2].value));
  EXPECT_EQ(QueryText(path, "SELECT value IS NULL FROM metric_results WHERE metric = 'm2'"), "1");
  absl::StatusOr<std::vector<SplitSummary>> splits = store->GetSplits(a);
  ASSERT_TRUE(splits.ok());
  ASSERT_EQ(splits->size(), 1u);
  EXPECT_EQ((*splits)[0].dataset, "a2-val");
  EXPECT_EQ((*splits)[0].failed_scenes, 1);
  absl::StatusOr<std::vector<SceneRow>> scenes = store->GetScenes(a, 10, 0);
  ASSERT_TRUE(scenes.ok());
  ASSERT_EQ(scenes->size(), 1u);
  EXPECT_EQ((*scenes)[0].metrics_json, "{\"minADE6\":1.0}");
  EXPECT_EQ((*scenes)[0].predict_ms, 1.5);

  // Illegal transitions.
  EXPECT_EQ(store->FinishSubmission(a, results, kNow).code(),
            absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store->FailSubmission(a, "late", kNow).code(), absl::StatusCode::kFailedPrecondition);
  EXPECT_EQ(store->FinishSubmission(b, results, kNow).code(),
            absl::StatusCode::kFailedPrecondition);  // queued, not running
  EXPECT_EQ(store->FinishSubmission(999, results, kNow).code(), absl::StatusCode::kNotFound);

  // A queued one can fail; the queue then skips it.
  ASSERT_TRUE(store->FailSubmission(b, "upload incomplete", kNow + 30).ok());
  absl::StatusOr<Submission> failed = store->GetSubmission(b);
  EXPECT_EQ(failed->status, SubmissionStatus::kFailed);
  EXPECT_EQ(failed->failure_reason, "upload incomplete");
  EXPECT_EQ(store->FailSubmission(b, "again", kNow).code(), absl::StatusCode::kFailedPrecondition);
  absl::StatusOr<std::optional<Submission>> next = store->ClaimNextQueued(kNow + 40);
  ASSERT_TRUE(next.ok() && next->has_value());
  EXPECT_EQ((*next)->id, c);
  absl::StatusOr<std::optional<Submission>> empty = store->ClaimNextQueued(kNow + 50);
  ASSERT_TRUE(empty.ok());
  EXPECT_FALSE(empty->has_value());
}

TEST(StoreLifeCycleTest, ListSubmissionsNewestFirstWithFilters) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->UpsertSuite("other", "{}").ok());
  const SubmissionLimits limits{100, 100};
  const int64_t a = *store->CreateSubmission(PluginSubmission(user, "a"), limits, kNow);
  const int64_t b = *store->CreateSubmission(PluginSubmission(user, "b", "other"), limits, kNow);
  const int64_t c = *store->CreateSubmission(PluginSubmission(user, "c"), limits, kNow);
  ASSERT_TRUE(store->FailSubmission(c, "x", kNow).ok());

  absl::StatusOr<SubmissionPage> all = store->ListSubmissions(SubmissionFilter{});
  ASSERT_TRUE(all.ok());
  EXPECT_EQ(all->total, 3);
  ASSERT_EQ(all->submissions.size(), 3u);
  EXPECT_EQ(all->submissions[0].id, c);
  EXPECT_EQ(all->submissions[2].id, a);

  SubmissionFilter filter;
  filter.suite = kSuite;
  filter.limit = 1;
  filter.offset = 1;
  absl::StatusOr<SubmissionPage> page = store->ListSubmissions(filter);
  ASSERT_TRUE(page.ok());
  EXPECT_EQ(page->total, 2);
  ASSERT_EQ(page->submissions.size(), 1u);
  EXPECT_EQ(page->submissions[0].id, a);

  filter = SubmissionFilter{};
  filter.status = SubmissionStatus::kQueued;
  page = store->ListSubmissions(filter);
  ASSERT_TRUE(page.ok());
  EXPECT_EQ(page->total, 2);
  EXPECT_EQ(page->submissions[0].id, b);

  filter = SubmissionFilter{};
  filter.user = "nobody";
  EXPECT_EQ(store->ListSubmissions(filter)->total, 0);
  filter.limit = -1;
  EXPECT_EQ(store->ListSubmissions(filter).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(StoreLifeCycleTest, RemoteSubmissionStartsRunning) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  NewSubmission remote = PluginSubmission(user, "remote");
  remote.kind = SubmissionKind::kRemote;
  remote.initial_status = SubmissionStatus::kRunning;
  const int64_t id = *store->CreateSubmission(remote, {}, kNow);
  absl::StatusOr<Submission> submission = store->GetSubmission(id);
  ASSERT_TRUE(submission.ok());
  EXPECT_EQ(submission->status, SubmissionStatus::kRunning);
  EXPECT_EQ(submission->kind, SubmissionKind::kRemote);
  EXPECT_EQ(submission->started_unix_ms, kNow);
  // The queue holds plugin submissions waiting to run, not a running remote one.
  EXPECT_FALSE(store->ClaimNextQueued(kNow)->has_value());
  remote.initial_status = SubmissionStatus::kFinished;
  EXPECT_EQ(store->CreateSubmission(remote, {}, kNow).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(StoreRecoveryTest, RunningPluginRequeuedRunningRemoteFailed) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  const SubmissionLimits limits{100, 100};
  const int64_t plugin = *store->CreateSubmission(PluginSubmission(user, "p"), limits, kNow);
  const int64_t queued = *store->CreateSubmission(PluginSubmission(user, "q"), limits, kNow);
  NewSubmission remote = PluginSubmission(user, "r");
  remote.kind = SubmissionKind::kRemote;
  remote.initial_status = SubmissionStatus::kRunning;
  const int64_t remote_id = *store->CreateSubmission(remote, limits, kNow);
  ASSERT_EQ((*store->ClaimNextQueued(kNow + 1))->id, plugin);

  absl::StatusOr<RecoveryReport> report = store->RecoverAfterRestart(kNow + 100);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_EQ(report->requeued, 1);
  EXPECT_EQ(report->failed, 1);
  absl::StatusOr<Submission> requeued = store->GetSubmission(plugin);
  EXPECT_EQ(requeued->status, SubmissionStatus::kQueued);
  EXPECT_EQ(requeued->started_unix_ms, 0);
  absl::StatusOr<Submission> failed = store->GetSubmission(remote_id);
  EXPECT_EQ(failed->status, SubmissionStatus::kFailed);
  EXPECT_EQ(failed->finished_unix_ms, kNow + 100);
  EXPECT_THAT(failed->failure_reason, HasSubstr("server stopped"));
  EXPECT_EQ(store->GetSubmission(queued)->status, SubmissionStatus::kQueued);
  // The requeued one is still the oldest in the queue.
  EXPECT_EQ((*store->ClaimNextQueued(kNow + 200))->id, plugin);
}

// Finishes a new submission of `user` to `suite` with the given rows.
int64_t Finished(Store& store, int64_t user, const std::string& suite,
                 const std::vector<MetricRow>& rows) {
  const int64_t id =
      *store.CreateSubmission(PluginSubmission(user, "model", suite), {1000, 1000}, kNow);
  EXPECT_TRUE(store.ClaimNextQueued(kNow)->has_value());
  SubmissionResults results;
  results.metrics = rows;
  results.predict_ms_p50 = 4.0;
  results.predict_ms_p95 = 9.0;
  EXPECT_TRUE(store.FinishSubmission(id, results, kNow + 1).ok());
  return id;
}

std::vector<int64_t> Ids(const LeaderboardPage& page) {
  std::vector<int64_t> ids;
  for (const LeaderboardEntry& entry : page.entries) ids.push_back(entry.submission.id);
  return ids;
}

TEST(StoreLeaderboardTest, OrderTiesPagingAndFilters) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->UpsertSuite("other", "{}").ok());
  const auto fde = [](double v) {
    return std::vector<MetricRow>{{"ood", "minFDE6", v, v - 0.5, v + 0.5},
                                  {"id", "minFDE6", v / 2, std::nullopt, std::nullopt}};
  };
  const int64_t s1 = Finished(*store, user, kSuite, fde(3.0));
  const int64_t s2 = Finished(*store, user, kSuite, fde(1.0));
  const int64_t s3 = Finished(*store, user, kSuite, fde(2.0));
  const int64_t s4 = Finished(*store, user, kSuite, fde(1.0));
  // Not ranked: another metric only, a NaN value, another suite, failed, queued.
  Finished(*store, user, kSuite, {{"ood", "minADE6", 0.1, std::nullopt, std::nullopt}});
  Finished(*store, user, kSuite, fde(std::numeric_limits<double>::quiet_NaN()));
  Finished(*store, user, "other", fde(0.5));
  const int64_t failed = *store->CreateSubmission(PluginSubmission(user, "f"), {1000, 1000}, kNow);
  ASSERT_TRUE(store->FailSubmission(failed, "x", kNow).ok());
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "q"), {1000, 1000}, kNow).ok());

  LeaderboardQuery query;
  query.suite = kSuite;
  query.scope = "ood";
  query.metric = "minFDE6";
  absl::StatusOr<LeaderboardPage> ascending = store->Leaderboard(query);
  ASSERT_TRUE(ascending.ok()) << ascending.status();
  EXPECT_EQ(ascending->total, 4);
  // 1.0 (s2, older), 1.0 (s4), 2.0, 3.0.
  EXPECT_EQ(Ids(*ascending), (std::vector<int64_t>{s2, s4, s3, s1}));
  const LeaderboardEntry& best = ascending->entries[0];
  EXPECT_EQ(best.ranked_value, 1.0);
  EXPECT_EQ(best.predict_ms_p50, 4.0);
  EXPECT_EQ(best.predict_ms_p95, 9.0);
  ASSERT_EQ(best.metrics.size(), 2u);
  EXPECT_EQ(best.metrics[0].scope, "id");
  EXPECT_EQ(best.metrics[0].value, 0.5);
  EXPECT_EQ(best.metrics[1].ci_low, 0.5);
  EXPECT_EQ(best.metrics[1].ci_high, 1.5);
  EXPECT_EQ(best.submission.user, "alice");

  query.ascending = false;
  absl::StatusOr<LeaderboardPage> descending = store->Leaderboard(query);
  ASSERT_TRUE(descending.ok());
  EXPECT_EQ(Ids(*descending), (std::vector<int64_t>{s1, s3, s2, s4}));

  query.ascending = true;
  query.limit = 2;
  query.offset = 1;
  absl::StatusOr<LeaderboardPage> page = store->Leaderboard(query);
  ASSERT_TRUE(page.ok());
  EXPECT_EQ(page->total, 4);
  EXPECT_EQ(Ids(*page), (std::vector<int64_t>{s4, s3}));

  query.scope = "id";
  query.limit = 50;
  query.offset = 0;
  EXPECT_EQ(Ids(*store->Leaderboard(query)), (std::vector<int64_t>{s2, s4, s3, s1}));
  query.metric = "unknown";
  EXPECT_EQ(store->Leaderboard(query)->total, 0);
}

}  // namespace
}  // namespace trajbench::store
