// kill -9 durability: a child process drives the store through the life cycle and reports each
// committed finish to the parent over a pipe; the parent kills it with SIGKILL at random moments
// (a fixed seed) and checks after each kill that the reopened database is intact, that recovery
// leaves nothing running, and that every reported finish is there with all its rows.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "server/store/store.h"
#include "tests/unit/store/store_fixtures.h"

namespace trajbench::store {
namespace {

using testing::kNow;
using testing::kSuite;
using testing::PluginSubmission;
using testing::ResultsWithMetrics;
using testing::UniqueDbPath;

constexpr int kMetricRows = 10;

// The child's loop; never returns. Every third submission is left running (a crash mid-
// evaluation), every fifth is a remote one left running.
[[noreturn]] void DriveStore(const std::string& path, int report_fd) {
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
  if (!store.ok()) _exit(2);
  if (!(*store)->UpsertSuite(kSuite, "{}").ok()) _exit(3);
  absl::StatusOr<std::string> token = (*store)->CreateToken("child", "durability", kNow);
  if (!token.ok()) _exit(4);
  const int64_t user = (*store)->Authenticate(*token)->user_id;
  const SubmissionLimits unlimited{1 << 30, 1 << 30};
  for (int64_t i = 0;; ++i) {
    NewSubmission submission = PluginSubmission(user, "m");
    if (i % 5 == 4) {
      submission.kind = SubmissionKind::kRemote;
      submission.initial_status = SubmissionStatus::kRunning;
    }
    absl::StatusOr<int64_t> id = (*store)->CreateSubmission(submission, unlimited, kNow + i);
    if (!id.ok()) _exit(5);
    if (i % 5 == 4) continue;
    absl::StatusOr<std::optional<Submission>> claimed = (*store)->ClaimNextQueued(kNow + i);
    if (!claimed.ok() || !claimed->has_value()) _exit(6);
    if (i % 3 == 2) continue;
    const int64_t running = (*claimed)->id;
    if (!(*store)->FinishSubmission(running, ResultsWithMetrics(kMetricRows), kNow + i).ok()) {
      _exit(7);
    }
    if (write(report_fd, &running, sizeof(running)) != sizeof(running)) _exit(8);
  }
}

std::string IntegrityCheck(const std::string& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr), SQLITE_OK);
  std::string result;
  while (sqlite3_step(statement) == SQLITE_ROW) {
    result += reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return result;
}

TEST(StoreDurabilityTest, SurvivesKillNineAtRandomMoments) {
  const std::string path = UniqueDbPath("db");
  std::mt19937 random(20261213);
  std::uniform_int_distribution<int> delay_ms(30, 250);
  std::set<int64_t> reported;
  constexpr int kRounds = 6;
  for (int round = 0; round < kRounds; ++round) {
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      close(pipe_fds[0]);
      DriveStore(path, pipe_fds[1]);
    }
    close(pipe_fds[1]);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(random)));
    ASSERT_EQ(kill(child, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "round " << round << ": the child exited with "
                                     << WEXITSTATUS(status) << " before the kill";
    int64_t id = 0;
    while (read(pipe_fds[0], &id, sizeof(id)) == sizeof(id)) reported.insert(id);
    close(pipe_fds[0]);

    EXPECT_EQ(IntegrityCheck(path), "ok") << "round " << round;
    absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
    ASSERT_TRUE(store.ok()) << store.status();
    ASSERT_TRUE((*store)->RecoverAfterRestart(kNow).ok());
    SubmissionFilter running;
    running.status = SubmissionStatus::kRunning;
    EXPECT_EQ((*store)->ListSubmissions(running)->total, 0) << "round " << round;
    for (const int64_t finished : reported) {
      absl::StatusOr<Submission> submission = (*store)->GetSubmission(finished);
      ASSERT_TRUE(submission.ok()) << "round " << round << " id " << finished;
      EXPECT_EQ(submission->status, SubmissionStatus::kFinished) << "id " << finished;
      EXPECT_EQ((*store)->GetMetrics(finished)->size(), static_cast<size_t>(kMetricRows))
          << "id " << finished;
    }
  }
  // The kills must have landed after some work for the test to mean anything.
  EXPECT_GT(reported.size(), 10u);
}

}  // namespace
}  // namespace trajbench::store
