// Visibility and concurrency of the store: a finish is atomic for readers, and a reader holding a
// snapshot never blocks the writer.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "server/store/store.h"
#include "tests/unit/store/store_fixtures.h"

namespace trajbench::store {
namespace {

using testing::kNow;
using testing::OpenWithUser;
using testing::PluginSubmission;
using testing::ResultsWithMetrics;
using testing::UniqueDbPath;

constexpr int kMetricRows = 40;
constexpr int kSubmissions = 25;

// Writes kSubmissions submissions through the life cycle; `latest` holds the newest id.
void WriteSubmissions(Store& store, int64_t user, std::atomic<int64_t>& latest) {
  for (int i = 0; i < kSubmissions; ++i) {
    absl::StatusOr<int64_t> id =
        store.CreateSubmission(PluginSubmission(user, "m"), {1000, 1000}, kNow + i);
    ASSERT_TRUE(id.ok()) << id.status();
    latest = *id;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_TRUE(store.ClaimNextQueued(kNow + i)->has_value());
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_TRUE(store.FinishSubmission(*id, ResultsWithMetrics(kMetricRows), kNow + i).ok());
  }
}

TEST(StoreVisibilityTest, ReadersSeeAFinishWithAllItsRowsOrNothing) {
  int64_t user = 0;
  const std::string path = UniqueDbPath("db");
  std::unique_ptr<Store> store = OpenWithUser(path, &user);
  ASSERT_NE(store, nullptr);
  std::atomic<int64_t> latest{0};
  std::atomic<bool> done{false};
  // `done` is set however the writer ends, so that a failed write fails the test, not hangs it.
  std::thread writer([&] {
    WriteSubmissions(*store, user, latest);
    done = true;
  });

  // Through the store's API: status first, then the rows (finished is final, so a finished
  // submission must show all its rows), and rows first, then the status.
  int64_t finished_seen = 0;
  int64_t running_seen = 0;
  // Through a raw connection, status and row count in one snapshot.
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &raw), SQLITE_OK);
  sqlite3_busy_timeout(raw, 5000);
  sqlite3_stmt* snapshot = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(raw,
                               "SELECT s.status, (SELECT COUNT(*) FROM metric_results m WHERE "
                               "m.submission_id = s.id) FROM submissions s WHERE s.id = ?",
                               -1, &snapshot, nullptr),
            SQLITE_OK);
  while (!done) {
    const int64_t id = latest;
    if (id == 0) continue;
    absl::StatusOr<Submission> submission = store->GetSubmission(id);
    absl::StatusOr<std::vector<MetricRow>> after = store->GetMetrics(id);
    if (!submission.ok() || !after.ok()) {
      ADD_FAILURE() << submission.status() << " / " << after.status();
      break;
    }
    if (submission->status == SubmissionStatus::kFinished) {
      ++finished_seen;
      EXPECT_EQ(after->size(), static_cast<size_t>(kMetricRows));
    }
    absl::StatusOr<std::vector<MetricRow>> before = store->GetMetrics(id);
    absl::StatusOr<Submission> then = store->GetSubmission(id);
    if (!before.ok() || !then.ok()) {
      ADD_FAILURE() << before.status() << " / " << then.status();
      break;
    }
    if (!before->empty()) {
      EXPECT_EQ(before->size(), static_cast<size_t>(kMetricRows));
      EXPECT_EQ(then->status, SubmissionStatus::kFinished);
    }
    sqlite3_reset(snapshot);
    sqlite3_bind_int64(snapshot, 1, id);
    if (sqlite3_step(snapshot) != SQLITE_ROW) {
      ADD_FAILURE() << "no row for submission " << id;
      break;
    }
    const std::string status = reinterpret_cast<const char*>(sqlite3_column_text(snapshot, 0));
    const int64_t rows = sqlite3_column_int64(snapshot, 1);
    if (status == "finished") {
      EXPECT_EQ(rows, kMetricRows);
    } else {
      if (status == "running") ++running_seen;
      EXPECT_EQ(rows, 0) << "status " << status;
    }
  }
  writer.join();
  sqlite3_finalize(snapshot);
  sqlite3_close(raw);
  // The poll must have caught both states for the test to mean anything.
  EXPECT_GT(finished_seen, 0);
  EXPECT_GT(running_seen, 0);
}

TEST(StoreVisibilityTest, AnOpenReadSnapshotDoesNotBlockTheWriter) {
  int64_t user = 0;
  const std::string path = UniqueDbPath("db");
  std::unique_ptr<Store> store = OpenWithUser(path, &user);
  ASSERT_NE(store, nullptr);
  ASSERT_TRUE(store->CreateSubmission(PluginSubmission(user, "a"), {100, 100}, kNow).ok());

  sqlite3* reader = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &reader), SQLITE_OK);
  const auto count = [reader] {
    sqlite3_stmt* statement = nullptr;
    EXPECT_EQ(
        sqlite3_prepare_v2(reader, "SELECT COUNT(*) FROM submissions", -1, &statement, nullptr),
        SQLITE_OK);
    EXPECT_EQ(sqlite3_step(statement), SQLITE_ROW);
    const int64_t n = sqlite3_column_int64(statement, 0);
    sqlite3_finalize(statement);
    return n;
  };
  ASSERT_EQ(sqlite3_exec(reader, "BEGIN", nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_EQ(count(), 1);  // the snapshot starts here

  // The writer commits several transactions while the snapshot is open; with a blocked writer
  // each would wait for the store's busy timeout (10 s) and fail.
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<int64_t> id =
      store->CreateSubmission(PluginSubmission(user, "b"), {100, 100}, kNow + 1);
  ASSERT_TRUE(id.ok()) << id.status();
  ASSERT_TRUE(store->ClaimNextQueued(kNow + 2)->has_value());
  ASSERT_TRUE(store->FailSubmission(*id, "x", kNow + 3).ok());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0);
  // The store's own readers see the commits; the open snapshot still sees the old state.
  EXPECT_EQ(store->ListSubmissions(SubmissionFilter{})->total, 2);
  EXPECT_EQ(count(), 1);
  ASSERT_EQ(sqlite3_exec(reader, "COMMIT", nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_EQ(count(), 2);
  sqlite3_close(reader);
}

TEST(StoreVisibilityTest, ManyThreadsReadWhileOneWrites) {
  int64_t user = 0;
  std::unique_ptr<Store> store = OpenWithUser(UniqueDbPath("db"), &user);
  ASSERT_NE(store, nullptr);
  std::atomic<int64_t> latest{0};
  std::atomic<bool> done{false};
  // `done` is set however the writer ends, so that a failed write fails the test, not hangs it.
  std::thread writer([&] {
    WriteSubmissions(*store, user, latest);
    done = true;
  });
  std::vector<std::thread> readers;
  std::atomic<int> errors{0};
  for (int r = 0; r < 8; ++r) {
    readers.emplace_back([&] {
      LeaderboardQuery query;
      query.suite = testing::kSuite;
      query.metric = "m1";
      int64_t last_total = 0;
      while (!done) {
        absl::StatusOr<LeaderboardPage> page = store->Leaderboard(query);
        if (!page.ok() || page->total < last_total) ++errors;
        if (page.ok()) last_total = page->total;
      }
    });
  }
  writer.join();
  for (std::thread& reader : readers) reader.join();
  EXPECT_EQ(errors, 0);
  LeaderboardQuery query;
  query.suite = testing::kSuite;
  query.metric = "m1";
  EXPECT_EQ(store->Leaderboard(query)->total, kSubmissions);
}

}  // namespace
}  // namespace trajbench::store
