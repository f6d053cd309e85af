// `trajbench serve` as a child process: SIGTERM during an evaluation shuts the server down
// gracefully — exit status 0 within the drain timeout, and no submission left running.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "server/rpc/plugin_scheduler.h"
#include "tests/unit/rpc/server_process.h"

namespace trajbench::rpc {
namespace {

TEST(ServerShutdownTest, SigtermDrainsThenFailsTheRunningEvaluation) {
  const testing::Bench bench = testing::MakeBench();
  const std::string token = testing::CreateToken(bench.db_path, "alice");
  // Drain 1 s; the slow plugin needs 8 scenes x 1 s, so the drain deadline cuts it off.
  testing::ServerProcess server(bench, 1.0);
  ASSERT_GT(server.port(), 0);
  auto stub = testing::Connect(server.port());
  trajbench::v1::SubmitPluginResponse response;
  const grpc::Status submitted = testing::Submit(
      *stub, token,
      testing::UploadOf(testing::PluginPath("fault"), R"({"mode": "slow", "sleep_ms": 1000})"),
      response);
  ASSERT_TRUE(submitted.ok()) << submitted.error_message();
  const auto running_by = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (testing::GetSubmission(*stub, response.submission_id()).status() !=
             trajbench::v1::SUBMISSION_STATUS_RUNNING &&
         std::chrono::steady_clock::now() < running_by) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const auto signalled = std::chrono::steady_clock::now();
  server.Signal(SIGTERM);
  // Drain 1 s + a scene in flight (1 s) + the call grace (2 s), with room for a loaded machine.
  const std::optional<int> status = server.WaitForExit(std::chrono::seconds(15));
  ASSERT_TRUE(status.has_value()) << "the server did not exit after SIGTERM";
  EXPECT_TRUE(WIFEXITED(*status));
  EXPECT_EQ(WEXITSTATUS(*status), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - signalled, std::chrono::seconds(15));

  auto db = store::Store::Open(bench.db_path);
  ASSERT_TRUE(db.ok()) << db.status();
  auto stored = (*db)->GetSubmission(response.submission_id());
  ASSERT_TRUE(stored.ok()) << stored.status();
  EXPECT_EQ(stored->status, store::SubmissionStatus::kFailed);
  EXPECT_EQ(stored->failure_reason, kShutdownFailureReason);
}

}  // namespace
}  // namespace trajbench::rpc
