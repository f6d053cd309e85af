// RecordEvaluationEnd: how the scheduler writes the end of an evaluation to a real store on a
// temporary database (removed at the end of each test), including the store refusing.
#include "server/rpc/plugin_scheduler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/store/store.h"
#include "tests/unit/eval/eval_fixtures.h"

namespace trajbench::rpc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr char kSuite[] = "toy-suite";
constexpr int64_t kNow = 1'700'000'000'000;

class RecordEvaluationEndTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = eval::testing::UniqueTempPath("scheduler");
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    absl::StatusOr<std::unique_ptr<store::Store>> opened = store::Store::Open(dir_ + "/store.db");
    ASSERT_TRUE(opened.ok()) << opened.status();
    store_ = std::move(*opened);
    ASSERT_TRUE(store_->UpsertSuite(kSuite, "{}").ok());
    absl::StatusOr<std::string> token = store_->CreateToken("alice", "test", kNow);
    ASSERT_TRUE(token.ok()) << token.status();
    absl::StatusOr<store::TokenInfo> info = store_->Authenticate(*token);
    ASSERT_TRUE(info.ok()) << info.status();
    user_id_ = info->user_id;
  }

  void TearDown() override {
    store_.reset();
    std::error_code error;
    fs::remove_all(dir_, error);
  }

  // A queued submission; claimed (running) when `claim`.
  int64_t NewSubmission(bool claim) {
    store::NewSubmission submission;
    submission.suite = kSuite;
    submission.user_id = user_id_;
    submission.name = "plugin";
    absl::StatusOr<int64_t> id = store_->CreateSubmission(submission, {}, kNow);
    EXPECT_TRUE(id.ok()) << id.status();
    if (claim) {
      absl::StatusOr<std::optional<store::Submission>> claimed = store_->ClaimNextQueued(kNow);
      EXPECT_TRUE(claimed.ok() && claimed->has_value());
    }
    return id.value_or(0);
  }

  store::SubmissionStatus StoredStatus(int64_t id) {
    absl::StatusOr<store::Submission> row = store_->GetSubmission(id);
    EXPECT_TRUE(row.ok()) << row.status();
    return row.ok() ? row->status : store::SubmissionStatus::kQueued;
  }

  std::string dir_;
  std::unique_ptr<store::Store> store_;
  int64_t user_id_ = 0;
};

TEST_F(RecordEvaluationEndTest, ResultsOfARunningSubmissionFinishIt) {
  const int64_t id = NewSubmission(/*claim=*/true);
  const EvaluationEnd end = RecordEvaluationEnd(*store_, id, store::SubmissionResults{}, kNow + 1);
  EXPECT_EQ(end.status, store::SubmissionStatus::kFinished);
  EXPECT_EQ(StoredStatus(id), store::SubmissionStatus::kFinished);
}

TEST_F(RecordEvaluationEndTest, AnEvaluationErrorFailsTheSubmissionWithItsMessage) {
  const int64_t id = NewSubmission(/*claim=*/true);
  const EvaluationEnd end =
      RecordEvaluationEnd(*store_, id, absl::InternalError("scene s1: plugin crashed"), kNow + 1);
  EXPECT_EQ(end.status, store::SubmissionStatus::kFailed);
  EXPECT_EQ(end.failure_reason, "scene s1: plugin crashed");
  absl::StatusOr<store::Submission> row = store_->GetSubmission(id);
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->status, store::SubmissionStatus::kFailed);
  EXPECT_EQ(row->failure_reason, "scene s1: plugin crashed");
}

// The store refuses to finish a submission that is not running (store.h): the submission is
// failed instead, with the reason naming the storing step.
TEST_F(RecordEvaluationEndTest, WhenFinishingFailsTheSubmissionIsFailedWithTheReason) {
  const int64_t id = NewSubmission(/*claim=*/false);
  const EvaluationEnd end = RecordEvaluationEnd(*store_, id, store::SubmissionResults{}, kNow + 1);
  EXPECT_EQ(end.status, store::SubmissionStatus::kFailed);
  EXPECT_THAT(end.failure_reason, HasSubstr("storing the results failed"));
  absl::StatusOr<store::Submission> row = store_->GetSubmission(id);
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->status, store::SubmissionStatus::kFailed);
  EXPECT_THAT(row->failure_reason, HasSubstr("storing the results failed"));
}

// A submission that already failed can neither be finished nor failed again (store.h): one line
// on stderr names the submission; the earlier failure stays in the store.
TEST_F(RecordEvaluationEndTest, WhenFailingFailsTooOneStderrLineNamesTheSubmission) {
  const int64_t id = NewSubmission(/*claim=*/true);
  ASSERT_TRUE(store_->FailSubmission(id, "first failure", kNow + 1).ok());
  ::testing::internal::CaptureStderr();
  const EvaluationEnd end = RecordEvaluationEnd(*store_, id, store::SubmissionResults{}, kNow + 2);
  const std::string logged = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(end.status, store::SubmissionStatus::kFailed);
  EXPECT_THAT(logged, HasSubstr(absl::StrCat("submission ", id, ":")));
  EXPECT_THAT(logged, HasSubstr("storing the results failed"));
  EXPECT_EQ(std::count(logged.begin(), logged.end(), '\n'), 1) << logged;
  absl::StatusOr<store::Submission> row = store_->GetSubmission(id);
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->failure_reason, "first failure");
}

}  // namespace
}  // namespace trajbench::rpc
