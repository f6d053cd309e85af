// ProgressBoard: versions, and the retention of entries whose submission ended.
#include "server/rpc/progress_board.h"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>

namespace trajbench::rpc {
namespace {

ProgressSnapshot WithStatus(store::SubmissionStatus status) {
  ProgressSnapshot snapshot;
  snapshot.status = status;
  return snapshot;
}

TEST(ProgressBoardTest, WaitNewerSeesEachPublishOnce) {
  ProgressBoard board;
  EXPECT_FALSE(board.WaitNewer(7, 0, absl::ZeroDuration()).has_value());
  board.Publish(7, WithStatus(store::SubmissionStatus::kRunning));
  std::optional<ProgressSnapshot> first = board.WaitNewer(7, 0, absl::ZeroDuration());
  ASSERT_TRUE(first.has_value());
  EXPECT_GT(first->version, 0u);
  // Nothing newer: the current snapshot with the same version after the timeout.
  std::optional<ProgressSnapshot> same = board.WaitNewer(7, first->version, absl::Milliseconds(1));
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(same->version, first->version);
  board.Forget(7);
  EXPECT_FALSE(board.WaitNewer(7, 0, absl::ZeroDuration()).has_value());
}

// Retention 50 ms: 100 ms after a finished and a failed publish both entries are gone, while a
// running entry published at the same time stays (only ended submissions are forgotten).
TEST(ProgressBoardTest, EndedEntriesAreForgottenAfterTheRetention) {
  ProgressBoard board(absl::Milliseconds(50));
  board.Publish(1, WithStatus(store::SubmissionStatus::kFinished));
  board.Publish(2, WithStatus(store::SubmissionStatus::kFailed));
  board.Publish(3, WithStatus(store::SubmissionStatus::kRunning));
  EXPECT_TRUE(board.WaitNewer(1, 0, absl::ZeroDuration()).has_value());
  EXPECT_TRUE(board.WaitNewer(2, 0, absl::ZeroDuration()).has_value());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(board.WaitNewer(1, 0, absl::ZeroDuration()).has_value());
  EXPECT_FALSE(board.WaitNewer(2, 0, absl::ZeroDuration()).has_value());
  EXPECT_TRUE(board.WaitNewer(3, 0, absl::ZeroDuration()).has_value());
}

// An entry that runs again after it ended (a requeued submission) is no longer due: retention
// counts from the last ended publish only.
TEST(ProgressBoardTest, ARunningPublishCancelsTheRetention) {
  ProgressBoard board(absl::Milliseconds(50));
  board.Publish(1, WithStatus(store::SubmissionStatus::kFailed));
  board.Publish(1, WithStatus(store::SubmissionStatus::kRunning));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(board.WaitNewer(1, 0, absl::ZeroDuration()).has_value());
}

}  // namespace
}  // namespace trajbench::rpc
