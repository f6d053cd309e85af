// Durability of `trajbench serve` under SIGKILL: the server is killed at moments drawn from a
// fixed seed (during queued and running evaluations), restarted on the same database, and after
// every kill the database passes `PRAGMA integrity_check`; after the last restart no submission
// stays running (re-queued ones finish) and every submission seen finished before a kill is still
// finished with the same metrics.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <chrono>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "tests/unit/rpc/server_process.h"

namespace trajbench::rpc {
namespace {

std::string IntegrityCheck(const std::string& path) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return "cannot open";
  }
  std::string result;
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &statement, nullptr) == SQLITE_OK &&
      sqlite3_step(statement) == SQLITE_ROW) {
    result = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
  }
  sqlite3_finalize(statement);
  sqlite3_close(db);
  return result;
}

// Finished submissions -> their metric rows as "scope/metric" -> value.
std::map<int64_t, std::map<std::string, double>> FinishedMetrics(const std::string& db_path) {
  std::map<int64_t, std::map<std::string, double>> finished;
  auto db = store::Store::Open(db_path);
  EXPECT_TRUE(db.ok()) << db.status();
  if (!db.ok()) return finished;
  store::SubmissionFilter filter;
  filter.status = store::SubmissionStatus::kFinished;
  filter.limit = 1000;
  auto page = (*db)->ListSubmissions(filter);
  EXPECT_TRUE(page.ok()) << page.status();
  if (!page.ok()) return finished;
  for (const store::Submission& submission : page->submissions) {
    auto metrics = (*db)->GetMetrics(submission.id);
    EXPECT_TRUE(metrics.ok()) << metrics.status();
    if (!metrics.ok()) continue;
    for (const store::MetricRow& row : *metrics) {
      finished[submission.id][row.scope + "/" + row.metric] = row.value;
    }
  }
  return finished;
}

TEST(ServerKillTest, KillNineAtRandomMomentsLosesNothingFinished) {
  const testing::Bench bench = testing::MakeBench();
  const std::string token = testing::CreateToken(bench.db_path, "alice");
  const testing::Upload slow =
      testing::UploadOf(testing::PluginPath("fault"), R"({"mode": "slow", "sleep_ms": 100})");
  std::mt19937 random(20261213);
  std::uniform_int_distribution<int> kill_after_ms(300, 3000);
  std::map<int64_t, std::map<std::string, double>> seen_finished;
  for (int round = 0; round < 4; ++round) {
    testing::ServerProcess server(bench);
    ASSERT_GT(server.port(), 0) << "round " << round;
    auto stub = testing::Connect(server.port());
    for (int i = 0; i < 2; ++i) {
      trajbench::v1::SubmitPluginResponse response;
      const grpc::Status status = testing::Submit(*stub, token, slow, response);
      ASSERT_TRUE(status.ok()) << status.error_message();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms(random)));
    server.Signal(SIGKILL);
    ASSERT_TRUE(server.WaitForExit(std::chrono::seconds(10)).has_value());
    EXPECT_EQ(IntegrityCheck(bench.db_path), "ok") << "after kill " << round;
    for (const auto& [id, metrics] : FinishedMetrics(bench.db_path)) seen_finished[id] = metrics;
  }

  testing::ServerProcess server(bench);
  ASSERT_GT(server.port(), 0);
  auto stub = testing::Connect(server.port());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int64_t pending = -1;
  while (std::chrono::steady_clock::now() < deadline) {
    pending = 0;
    for (const trajbench::v1::SubmissionStatus status :
         {trajbench::v1::SUBMISSION_STATUS_QUEUED, trajbench::v1::SUBMISSION_STATUS_RUNNING}) {
      grpc::ClientContext context;
      trajbench::v1::ListSubmissionsRequest request;
      request.set_status(status);
      trajbench::v1::ListSubmissionsResponse response;
      ASSERT_TRUE(stub->ListSubmissions(&context, request, &response).ok());
      pending += response.total();
    }
    if (pending == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(pending, 0) << "submissions still queued or running after the restart";
  server.Signal(SIGTERM);
  ASSERT_TRUE(server.WaitForExit(std::chrono::seconds(30)).has_value());
  EXPECT_EQ(IntegrityCheck(bench.db_path), "ok");

  const auto finished = FinishedMetrics(bench.db_path);
  // Every submission made (4 rounds x 2) ended finished: the slow plugin answers every scene.
  EXPECT_EQ(finished.size(), 8u);
  for (const auto& [id, metrics] : seen_finished) {
    const auto it = finished.find(id);
    ASSERT_NE(it, finished.end()) << "submission " << id << " lost its finished state";
    EXPECT_EQ(it->second, metrics) << "submission " << id;
  }
}

}  // namespace
}  // namespace trajbench::rpc
