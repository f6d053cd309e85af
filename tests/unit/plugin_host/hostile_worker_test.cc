// The host against a worker that breaks the protocol (fixtures/hostile_worker.cc): every mode
// ends in an error naming the scene, never a crash and never a wait past the deadline plus
// slack, and where the misbehaving worker was killed the next call runs on a restarted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "absl/strings/str_cat.h"
#include "server/plugin_host/plugin_host.h"
#include "tests/unit/plugin_host/fault_helpers.h"
#include "tests/unit/plugin_host/test_scene.h"

namespace trajbench::plugin_host {
namespace {

using ::testing::HasSubstr;

constexpr auto kDeadline = std::chrono::milliseconds(500);
// The CI machine is a loaded 2-core one.
constexpr auto kSlack = std::chrono::seconds(2);

class HostileWorkerTest : public ::testing::Test {
 protected:
  // A predictor served by the hostile worker in `mode`; with `once`, only its first worker
  // misbehaves.
  std::unique_ptr<PluginPredictor> Open(const std::string& mode, bool once) {
    absl::StatusOr<std::unique_ptr<PluginPredictor>> opened = TryOpen(mode, once);
    EXPECT_TRUE(opened.ok()) << opened.status();
    return opened.ok() ? std::move(*opened) : nullptr;
  }

  absl::StatusOr<std::unique_ptr<PluginPredictor>> TryOpen(const std::string& mode, bool once) {
    setenv("TRAJBENCH_HOSTILE_MODE", mode.c_str(), 1);
    marker_ = absl::StrCat(::testing::TempDir(), "/hostile_once_", getpid(), "_", mode);
    std::remove(marker_.c_str());
    if (once) {
      setenv("TRAJBENCH_HOSTILE_ONCE", marker_.c_str(), 1);
    } else {
      unsetenv("TRAJBENCH_HOSTILE_ONCE");
    }
    PluginHostOptions options = FaultOptions(Isolation::kProcess, "none");
    options.worker_path = TRAJBENCH_HOSTILE_WORKER_PATH;
    options.deadline = absl::FromChrono(kDeadline);
    return OpenPluginPredictor(options);
  }

  // One Predict, timed.
  absl::StatusOr<metrics::Prediction> TimedPredict(PluginPredictor& predictor) {
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<metrics::Prediction> result =
        predictor.Predict(MakeTestScene(), MarginalRequest());
    EXPECT_LT(std::chrono::steady_clock::now() - start, kDeadline + kSlack);
    return result;
  }

  // The first call fails with `code` and `text`; the second runs on a restarted, valid worker.
  void ExpectErrorThenRecovery(const std::string& mode, absl::StatusCode code,
                               const std::string& text) {
    std::unique_ptr<PluginPredictor> predictor = Open(mode, /*once=*/true);
    ASSERT_NE(predictor, nullptr);
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<metrics::Prediction> failed = TimedPredict(*predictor);
    if (code == absl::StatusCode::kAborted) {
      // Killed at once: well before the 2 s a closed-but-living worker is given to exit.
      EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1500)) << mode;
    }
    EXPECT_EQ(failed.status().code(), code) << mode << ": " << failed.status();
    EXPECT_THAT(failed.status().message(), HasSubstr("scene 'scene-abc'")) << mode;
    EXPECT_THAT(failed.status().message(), HasSubstr(text)) << mode;
    absl::StatusOr<metrics::Prediction> next = TimedPredict(*predictor);
    ASSERT_TRUE(next.ok()) << mode << ": " << next.status();
    // The valid worker writes zeros: x of mode 0, agent 0, step 0 is 0.
    EXPECT_EQ(next->x(0, 0, 0), 0.0);
    EXPECT_EQ(predictor->stats().restarts, 1) << mode;
  }

  void TearDown() override {
    unsetenv("TRAJBENCH_HOSTILE_MODE");
    unsetenv("TRAJBENCH_HOSTILE_ONCE");
    std::remove(marker_.c_str());
  }

  std::string marker_;
};

TEST_F(HostileWorkerTest, ValidWorkerAnswers) {
  std::unique_ptr<PluginPredictor> predictor = Open("valid", false);
  ASSERT_NE(predictor, nullptr);
  EXPECT_EQ(predictor->info().name, "hostile");
  absl::StatusOr<metrics::Prediction> result = TimedPredict(*predictor);
  ASSERT_TRUE(result.ok()) << result.status();
  // 6 modes requested, equal probabilities 1/6.
  EXPECT_NEAR(result->probabilities[5], 1.0 / 6, 1e-15);
}

TEST_F(HostileWorkerTest, MessageLongerThanItsPayloadIsAViolation) {
  ExpectErrorThenRecovery("long_message", absl::StatusCode::kAborted,
                          "protocol violation: malformed reply: worker message shorter");
}

TEST_F(HostileWorkerTest, ShortReplyIsAViolation) {
  // A PredictReply header is 40 bytes: 7 x 4-byte fields, 4 bytes of padding, an 8-byte number.
  ExpectErrorThenRecovery("short", absl::StatusCode::kAborted, "reply of 4 bytes, 40 expected");
}

TEST_F(HostileWorkerTest, OversizedReplyIsAViolation) {
  // 2 * 64 KiB = 131072 bytes, above the 65536-byte maximum.
  ExpectErrorThenRecovery("oversized", absl::StatusCode::kAborted, "message of 131072 bytes");
}

TEST_F(HostileWorkerTest, UnsolicitedReplyIsAViolation) {
  // Seen either before the request is sent or as the answer to it (numbered 0, 1 expected).
  ExpectErrorThenRecovery("unsolicited", absl::StatusCode::kAborted, "protocol violation");
}

TEST_F(HostileWorkerTest, WrongSequenceNumberIsAViolation) {
  // The first request is number 1, the worker answers 2.
  ExpectErrorThenRecovery("wrong_sequence", absl::StatusCode::kAborted,
                          "reply numbered 2, 1 expected");
}

TEST_F(HostileWorkerTest, FdInAReplyIsAViolation) {
  ExpectErrorThenRecovery("fd_in_reply", absl::StatusCode::kAborted, "unexpected or too many fds");
}

TEST_F(HostileWorkerTest, WorkerCannotReportUnavailable) {
  // Unavailable is the host's own decision: a worker's host_error of that code becomes Internal.
  ExpectErrorThenRecovery("host_error_unavailable", absl::StatusCode::kInternal, ": worker: ");
}

TEST_F(HostileWorkerTest, WorkerThatNeverReadsMissesTheDeadline) {
  ExpectErrorThenRecovery("never_read", absl::StatusCode::kDeadlineExceeded,
                          "no answer within 500 ms");
}

TEST_F(HostileWorkerTest, InitRefusalCannotBeUnavailable) {
  absl::StatusOr<std::unique_ptr<PluginPredictor>> opened =
      TryOpen("refuse_init_unavailable", false);
  EXPECT_EQ(opened.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(opened.status().message(), HasSubstr("hostile: refused"));
}

TEST_F(HostileWorkerTest, FailedRestartFailsTheSceneUntilRestartsRunOut) {
  std::unique_ptr<PluginPredictor> predictor = Open("die_then_refuse", /*once=*/true);
  ASSERT_NE(predictor, nullptr);
  absl::StatusOr<metrics::Prediction> died = TimedPredict(*predictor);
  EXPECT_EQ(died.status().code(), absl::StatusCode::kAborted);
  EXPECT_THAT(died.status().message(), HasSubstr("worker exited with status 3"));
  // max_restarts is 4 (FaultOptions): four failed restarts fail their scenes, then Unavailable.
  for (int i = 0; i < 4; ++i) {
    absl::StatusOr<metrics::Prediction> refused = TimedPredict(*predictor);
    EXPECT_EQ(refused.status().code(), absl::StatusCode::kAborted) << i;
    EXPECT_THAT(refused.status().message(), HasSubstr("cannot restart the worker")) << i;
  }
  EXPECT_EQ(TimedPredict(*predictor).status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(predictor->stats().restarts, 4);
}

TEST_F(HostileWorkerTest, ModesAboveTheCapacityAreInvalidArgument) {
  std::unique_ptr<PluginPredictor> predictor = Open("too_many_modes", false);
  ASSERT_NE(predictor, nullptr);
  absl::StatusOr<metrics::Prediction> result = TimedPredict(*predictor);
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument) << result.status();
  // 6 requested, 7 reported.
  EXPECT_THAT(result.status().message(), HasSubstr("plugin returned 7 modes, [1, 6] requested"));
  // The worker itself followed the protocol: the next call is served by the same one.
  EXPECT_EQ(TimedPredict(*predictor).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(predictor->stats().restarts, 0);
}

TEST_F(HostileWorkerTest, NegativeShapeIsInvalidArgument) {
  std::unique_ptr<PluginPredictor> predictor = Open("negative_shape", false);
  ASSERT_NE(predictor, nullptr);
  absl::StatusOr<metrics::Prediction> result = TimedPredict(*predictor);
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInvalidArgument) << result.status();
  EXPECT_THAT(result.status().message(), HasSubstr("plugin returned -5 agents, 1 requested"));
}

}  // namespace
}  // namespace trajbench::plugin_host
