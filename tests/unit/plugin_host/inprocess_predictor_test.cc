#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "server/plugin_host/plugin_host.h"
#include "tests/unit/plugin_host/fault_helpers.h"
#include "tests/unit/plugin_host/test_scene.h"

namespace trajbench::plugin_host {
namespace {

using ::testing::HasSubstr;

absl::StatusOr<metrics::Prediction> RunOnce(Isolation isolation, const std::string& mode) {
  auto predictor = OpenPlugin(FaultOptions(isolation, mode));
  if (!predictor.ok()) return predictor.status();
  return (*predictor)->Predict(MakeTestScene(), MarginalRequest());
}

TEST(InProcessPredictorTest, NoneAnswersConstantVelocity) {
  auto prediction = RunOnce(Isolation::kInProcess, "none");
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  // Agent 0 at the current step: (4, -4), velocity (1, -1); step 0 is 0.1 s ahead.
  EXPECT_NEAR(prediction->x(0, 0, 0), 4.1, 1e-12);
  EXPECT_NEAR(prediction->y(0, 0, 0), -4.1, 1e-12);
}

TEST(InProcessPredictorTest, FaultsBehaveAsInProcessIsolation) {
  for (const char* mode :
       {"nan", "inf", "wrong_shape", "wrong_steps", "zero_modes", "too_many_modes", "bad_probs"}) {
    EXPECT_EQ(RunOnce(Isolation::kInProcess, mode).status().code(),
              absl::StatusCode::kInvalidArgument)
        << mode;
  }
  auto thrown = RunOnce(Isolation::kInProcess, "throw");
  EXPECT_EQ(thrown.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(thrown.status().message(), HasSubstr("fault: thrown on purpose"));
}

TEST(InProcessPredictorTest, OutputIsReadFromTheHostStorageNotThePluginPointers) {
  // The plugin redirects the buffer pointers to NaN arrays after answering: the host's own
  // storage still holds agent 0 at current (4, -4) with velocity (1, -1), so step 0 (0.1 s
  // ahead) is x = 4.1.
  auto prediction = RunOnce(Isolation::kInProcess, "redirect_output");
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  EXPECT_NEAR(prediction->x(0, 0, 0), 4.1, 1e-12);
  EXPECT_NEAR(prediction->probabilities[0], 1.0 / 6, 1e-12);
}

TEST(InProcessPredictorTest, WritingIsNotSandboxed) {
  EXPECT_THAT(RunOnce(Isolation::kInProcess, "open_socket").status().message(),
              HasSubstr("open_socket allowed"));
}

// Four threads x 25 calls on two instances: every answer is the constant-velocity value of the
// agent asked for (agent a at step 0: (a + 4 + (1 + a) 0.1, 2 a - 4 - 0.1)).
void CheckConcurrentCalls(Isolation isolation) {
  PluginHostOptions options = FaultOptions(isolation, "none");
  options.instances = 2;
  auto predictor = OpenPlugin(options);
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  std::vector<std::thread> threads;
  std::vector<int> failures(4, 0);
  for (int thread = 0; thread < 4; ++thread) {
    threads.emplace_back([&, thread] {
      const scene::SceneInput input = MakeTestScene();
      for (int call = 0; call < 25; ++call) {
        predictor::PredictRequest request = MarginalRequest();
        const int a = (thread + call) % 3;
        request.output_agents = {a};
        auto prediction = (*predictor)->Predict(input, request);
        if (!prediction.ok() ||
            std::abs(prediction->x(0, 0, 0) - (a + 4 + (1 + a) * 0.1)) > 1e-12 ||
            std::abs(prediction->y(0, 0, 0) - (2 * a - 4 - 0.1)) > 1e-12) {
          ++failures[thread];
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(failures, std::vector<int>(4, 0));
}

TEST(InProcessPredictorTest, ConcurrentCallsOnTwoInstances) {
  CheckConcurrentCalls(Isolation::kInProcess);
}

TEST(InProcessPredictorTest, ConcurrentCallsOnTwoWorkers) {
  CheckConcurrentCalls(Isolation::kProcess);
}

}  // namespace
}  // namespace trajbench::plugin_host
