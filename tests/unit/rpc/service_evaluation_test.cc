// Plugin submissions evaluated by a real server on loopback: watch, results, leaderboard, fault
// isolation and concurrent readers.
//
// The scenes are straight lines at a constant 10 m/s (eval_fixtures.h), so the constant velocity
// baseline extrapolates every future exactly: minADE6 = minFDE6 = MR6 = 0 on both splits and every
// delta is 0 - 0 = 0. The same numbers must come out of eval::Evaluate of the same plugin on the
// same cache.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "server/eval/evaluator.h"
#include "server/plugin_host/plugin_host.h"
#include "tests/unit/rpc/rpc_test_bench.h"

namespace trajbench::rpc {
namespace {

using testing::Bench;

class ServiceEvaluationTest : public ::testing::Test {
 protected:
  void StartWith(int workers) {
    bench_ = testing::MakeBench();
    token_ = testing::CreateToken(bench_.db_path, "alice");
    ServerOptions options = testing::OptionsFor(bench_);
    options.evaluation_workers = workers;
    options.limits.max_concurrent = 10;
    server_ = testing::StartServer(options);
    ASSERT_NE(server_, nullptr);
    stub_ = testing::Connect(server_->port());
  }

  int64_t SubmitOk(const std::string& plugin, const std::string& config = "{}") {
    trajbench::v1::SubmitPluginResponse response;
    const grpc::Status status = testing::Submit(
        *stub_, token_, testing::UploadOf(testing::PluginPath(plugin), config), response);
    EXPECT_TRUE(status.ok()) << plugin << ": " << status.error_message();
    return response.submission_id();
  }

  Bench bench_;
  std::string token_;
  std::unique_ptr<BenchmarkServer> server_;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub_;
};

// Evaluate of the plugin on `cache` with the options RunSuite documents for the suite.
eval::EvalResult EvaluateLocally(const std::string& plugin, const std::string& cache) {
  plugin_host::PluginHostOptions host;
  host.library_path = testing::PluginPath(plugin);
  host.isolation = plugin_host::Isolation::kProcess;
  host.worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  auto predictor = plugin_host::OpenPluginPredictor(host);
  EXPECT_TRUE(predictor.ok()) << predictor.status();
  eval::EvalOptions options;
  options.task = homogenize::Task::kMarginal;
  options.horizon_steps = eval::testing::kFuture;
  options.num_modes = 6;
  options.seed = 0;
  options.threads = 1;
  options.policy = eval::FailurePolicy::kCountFailed;
  auto result = eval::Evaluate(cache, **predictor, options);
  EXPECT_TRUE(result.ok()) << result.status();
  return result.ok() ? *result : eval::EvalResult{};
}

TEST_F(ServiceEvaluationTest, ConstantVelocityFinishesWithExactMetricsAndRanksFirst) {
  StartWith(1);
  const int64_t cv = SubmitOk("constant_velocity");
  const int64_t kalman = SubmitOk("poly_kalman");
  ASSERT_GT(cv, 0);
  ASSERT_GT(kalman, 0);

  const std::vector<trajbench::v1::SubmissionProgress> progress = testing::WatchToEnd(*stub_, cv);
  ASSERT_FALSE(progress.empty());
  int64_t previous = 0;
  for (const trajbench::v1::SubmissionProgress& message : progress) {
    EXPECT_GE(message.scenes_done(), previous);
    previous = message.scenes_done();
  }
  EXPECT_EQ(progress.back().status(), trajbench::v1::SUBMISSION_STATUS_FINISHED)
      << progress.back().failure_reason();
  // Every scene of both splits, each counted once: 4 + 4.
  EXPECT_EQ(progress.back().scenes_done(), testing::kIdScenes + testing::kOodScenes);
  const std::vector<trajbench::v1::SubmissionProgress> kalman_progress =
      testing::WatchToEnd(*stub_, kalman);
  ASSERT_FALSE(kalman_progress.empty());
  EXPECT_EQ(kalman_progress.back().status(), trajbench::v1::SUBMISSION_STATUS_FINISHED)
      << kalman_progress.back().failure_reason();

  const trajbench::v1::Submission submission = testing::GetSubmission(*stub_, cv, true);
  EXPECT_EQ(submission.status(), trajbench::v1::SUBMISSION_STATUS_FINISHED);
  EXPECT_EQ(submission.trained_on(), "toy-train");
  for (const char* metric : {"minADE6", "minFDE6", "MR6"}) {
    EXPECT_NEAR(testing::SplitMetric(submission, "id", metric), 0.0, 1e-9) << metric;
    EXPECT_NEAR(testing::SplitMetric(submission, "ood", metric), 0.0, 1e-9) << metric;
  }
  // Per-scene rows: the ID split only.
  EXPECT_EQ(submission.scenes_size(), testing::kIdScenes);
  for (const trajbench::v1::SceneResult& scene : submission.scenes()) {
    EXPECT_EQ(scene.scene_id().rfind("id-", 0), 0u) << scene.scene_id();
  }

  const eval::EvalResult id = EvaluateLocally("constant_velocity", bench_.id_cache);
  const eval::EvalResult ood = EvaluateLocally("constant_velocity", bench_.ood_cache);
  for (const char* metric : {"minADE6", "minFDE6", "MR6"}) {
    ASSERT_TRUE(id.metrics.count(metric)) << metric;
    EXPECT_EQ(testing::SplitMetric(submission, "id", metric), id.metrics.at(metric)) << metric;
    EXPECT_EQ(testing::SplitMetric(submission, "ood", metric), ood.metrics.at(metric)) << metric;
  }

  grpc::ClientContext context;
  trajbench::v1::GetLeaderboardRequest request;
  request.set_suite(testing::kSuite);
  trajbench::v1::Leaderboard board;
  ASSERT_TRUE(stub_->GetLeaderboard(&context, request, &board).ok());
  ASSERT_EQ(board.total(), 2);
  ASSERT_EQ(board.rows_size(), 2);
  // constant velocity scores 0, the best possible; a tie keeps the older submission first.
  EXPECT_EQ(board.rows(0).submission_id(), cv);
  EXPECT_EQ(board.rows(0).rank(), 1);
  EXPECT_EQ(board.rows(1).rank(), 2);
  EXPECT_LE(board.rows(0).ranked_value(), board.rows(1).ranked_value());
  for (const trajbench::v1::LeaderboardRow& row : board.rows()) {
    ASSERT_EQ(row.cells_size(), 3);
    EXPECT_EQ(row.cells(0).metric(), "minADE6");
    for (const trajbench::v1::LeaderboardCell& cell : row.cells()) {
      EXPECT_NEAR(cell.delta(), cell.ood().value() - cell.id().value(), 1e-9) << cell.metric();
    }
  }
}

TEST_F(ServiceEvaluationTest, FaultPluginsDoNotDisturbAnotherEvaluation) {
  StartWith(3);
  const int64_t crash = SubmitOk("fault", R"({"mode": "crash", "at_scene": 1})");
  const int64_t hang = SubmitOk("fault", R"({"mode": "hang"})");
  const int64_t cv = SubmitOk("constant_velocity");
  const std::vector<trajbench::v1::SubmissionProgress> progress = testing::WatchToEnd(*stub_, cv);
  ASSERT_FALSE(progress.empty());
  EXPECT_EQ(progress.back().status(), trajbench::v1::SUBMISSION_STATUS_FINISHED)
      << progress.back().failure_reason();
  const trajbench::v1::Submission submission = testing::GetSubmission(*stub_, cv);
  for (const char* metric : {"minADE6", "minFDE6"}) {
    EXPECT_NEAR(testing::SplitMetric(submission, "id", metric), 0.0, 1e-9) << metric;
    EXPECT_NEAR(testing::SplitMetric(submission, "ood", metric), 0.0, 1e-9) << metric;
  }
  // The crashing plugin's first scene is answered, the others kill its worker: failed scenes.
  const std::vector<trajbench::v1::SubmissionProgress> crashed = testing::WatchToEnd(*stub_, crash);
  ASSERT_FALSE(crashed.empty());
  const trajbench::v1::SubmissionProgress& last = crashed.back();
  EXPECT_TRUE(last.status() == trajbench::v1::SUBMISSION_STATUS_FAILED || last.scenes_failed() > 0)
      << last.failure_reason();
  (void)hang;
}

TEST_F(ServiceEvaluationTest, TwentyConcurrentLeaderboardReadersDuringAnEvaluation) {
  StartWith(1);
  const int64_t slow = SubmitOk("fault", R"({"mode": "slow", "sleep_ms": 200})");
  ASSERT_GT(slow, 0);
  std::atomic<int> failures{0};
  std::atomic<int> successes{0};
  std::vector<std::thread> readers;
  for (int r = 0; r < 20; ++r) {
    readers.emplace_back([&] {
      auto stub = testing::Connect(server_->port());
      for (int i = 0; i < 10; ++i) {
        grpc::ClientContext context;
        trajbench::v1::GetLeaderboardRequest request;
        request.set_suite(testing::kSuite);
        trajbench::v1::Leaderboard board;
        if (stub->GetLeaderboard(&context, request, &board).ok()) {
          ++successes;
        } else {
          ++failures;
        }
      }
    });
  }
  for (std::thread& reader : readers) reader.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(successes.load(), 200);
  const trajbench::v1::Submission running = testing::GetSubmission(*stub_, slow);
  EXPECT_NE(running.status(), trajbench::v1::SUBMISSION_STATUS_FAILED) << running.failure_reason();
}

}  // namespace
}  // namespace trajbench::rpc
