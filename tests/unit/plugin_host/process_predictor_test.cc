#include <dirent.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <string>

#include "server/plugin_host/plugin_host.h"
#include "tests/unit/plugin_host/fault_helpers.h"
#include "tests/unit/plugin_host/test_scene.h"

namespace trajbench::plugin_host {
namespace {

using ::testing::HasSubstr;

int CountOpenFds() {
  int count = 0;
  DIR* dir = opendir("/proc/self/fd");
  while (readdir(dir) != nullptr) ++count;
  closedir(dir);
  return count;
}

absl::StatusOr<metrics::Prediction> RunOnce(const PluginHostOptions& options) {
  auto predictor = OpenPlugin(options);
  if (!predictor.ok()) return predictor.status();
  return (*predictor)->Predict(MakeTestScene(), MarginalRequest());
}

TEST(ProcessPredictorTest, NoneAnswersConstantVelocity) {
  auto predictor = OpenPlugin(FaultOptions(Isolation::kProcess, "none"));
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  EXPECT_EQ((*predictor)->info().isolation, "process");
  EXPECT_EQ((*predictor)->info().num_modes, 6);
  predictor::PredictRequest request = MarginalRequest();
  request.output_agents = {1};
  auto prediction = (*predictor)->Predict(MakeTestScene(), request);
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  // Agent 1 at the current step (t index 4): (1 + 4, 2 - 4) = (5, -2), velocity (2, -1),
  // heading 0.1; output step 2 is 0.3 s ahead: (5.6, -2.3).
  EXPECT_EQ(prediction->num_modes, 6);
  EXPECT_NEAR(prediction->x(5, 0, 2), 5.6, 1e-12);
  EXPECT_NEAR(prediction->y(5, 0, 2), -2.3, 1e-12);
  EXPECT_NEAR(prediction->heading(5, 0, 2), 0.1, 1e-12);
  EXPECT_NEAR(prediction->probabilities[3], 1.0 / 6, 1e-12);
}

TEST(ProcessPredictorTest, CrashIsAbortedNamingSigsegvAndScene) {
  auto result = RunOnce(FaultOptions(Isolation::kProcess, "crash"));
  EXPECT_EQ(result.status().code(), absl::StatusCode::kAborted);
  EXPECT_THAT(result.status().message(), HasSubstr("scene 'scene-abc'"));
  EXPECT_THAT(result.status().message(), HasSubstr("signal 11 (SIGSEGV)"));
}

TEST(ProcessPredictorTest, AbortNamesSigabrt) {
  auto result = RunOnce(FaultOptions(Isolation::kProcess, "abort"));
  EXPECT_EQ(result.status().code(), absl::StatusCode::kAborted);
  EXPECT_THAT(result.status().message(), HasSubstr("SIGABRT"));
}

TEST(ProcessPredictorTest, HangExceedsTheDeadlineQuickly) {
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "hang");
  options.deadline = absl::Milliseconds(300);
  auto predictor = OpenPlugin(options);
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  // Only the Predict call is timed; 2 s of slack for a loaded 2-core CI machine.
  const auto start = std::chrono::steady_clock::now();
  auto result = (*predictor)->Predict(MakeTestScene(), MarginalRequest());
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(result.status().code(), absl::StatusCode::kDeadlineExceeded);
  EXPECT_THAT(result.status().message(), HasSubstr("scene 'scene-abc': no answer within 300 ms"));
  EXPECT_LT(elapsed, std::chrono::milliseconds(300) + std::chrono::seconds(2));
}

TEST(ProcessPredictorTest, DeadlineKillIsFollowedByARestartThatSucceeds) {
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "hang", /*at_scene=*/1);
  options.deadline = absl::Milliseconds(300);
  auto opened = OpenPluginPredictor(options);
  ASSERT_TRUE(opened.ok()) << opened.status();
  // Call 0 is before at_scene; call 1 hangs and is killed; call 2 runs on a new worker (its 0).
  EXPECT_TRUE((*opened)->Predict(MakeTestScene(), MarginalRequest()).ok());
  EXPECT_EQ((*opened)->Predict(MakeTestScene(), MarginalRequest()).status().code(),
            absl::StatusCode::kDeadlineExceeded);
  auto third = (*opened)->Predict(MakeTestScene(), MarginalRequest());
  ASSERT_TRUE(third.ok()) << third.status();
  // Agent 0: current (4, -4), velocity (1, -1); step 0 is 0.1 s ahead: x = 4.1.
  EXPECT_NEAR(third->x(0, 0, 0), 4.1, 1e-12);
  EXPECT_EQ((*opened)->stats().restarts, 1);
}

TEST(ProcessPredictorTest, OomIsResourceExhaustedNamingTheScene) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "skipped under AddressSanitizer: its shadow memory needs far more than the "
                  "256 MiB address space limit";
#endif
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "oom");
  options.address_space_bytes = 256LL << 20;
  auto result = RunOnce(options);
  EXPECT_EQ(result.status().code(), absl::StatusCode::kResourceExhausted) << result.status();
  EXPECT_THAT(result.status().message(), HasSubstr("scene 'scene-abc'"));
}

TEST(ProcessPredictorTest, CpuLimitIsABudgetPerScene) {
  // 1 CPU second per scene, 700 ms burnt per scene: 3 scenes use 2.1 s in all, more than one
  // budget, yet each stays within its own.
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "spin", 0, /*sleep_ms=*/700);
  options.cpu_seconds = 1;
  auto predictor = OpenPluginPredictor(options);
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  for (int i = 0; i < 3; ++i) {
    auto result = (*predictor)->Predict(MakeTestScene(), MarginalRequest());
    EXPECT_TRUE(result.ok()) << i << ": " << result.status();
  }
  EXPECT_EQ((*predictor)->stats().restarts, 0);
}

TEST(ProcessPredictorTest, SceneOverItsCpuBudgetIsResourceExhausted) {
  // 5 s of CPU against a budget of 1 s (plus under 1 s of rounding): SIGXCPU long before the
  // 10 s deadline.
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "spin", 0, /*sleep_ms=*/5000);
  options.cpu_seconds = 1;
  options.deadline = absl::Seconds(10);
  auto result = RunOnce(options);
  EXPECT_EQ(result.status().code(), absl::StatusCode::kResourceExhausted) << result.status();
  EXPECT_THAT(result.status().message(), HasSubstr("SIGXCPU"));
}

TEST(ProcessPredictorTest, MoreBadOutputsAreInvalidArgument) {
  auto inf = RunOnce(FaultOptions(Isolation::kProcess, "inf"));
  EXPECT_EQ(inf.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(inf.status().message(), HasSubstr("x = inf at mode 0"));
  // 3 steps requested (MarginalRequest), the plugin reports 2.
  auto steps = RunOnce(FaultOptions(Isolation::kProcess, "wrong_steps"));
  EXPECT_EQ(steps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(steps.status().message(), HasSubstr("plugin returned 2 steps, 3 requested"));
  // 6 modes requested: 0 and 7 are both outside [1, 6].
  auto zero = RunOnce(FaultOptions(Isolation::kProcess, "zero_modes"));
  EXPECT_EQ(zero.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(zero.status().message(), HasSubstr("plugin returned 0 modes, [1, 6] requested"));
  auto many = RunOnce(FaultOptions(Isolation::kProcess, "too_many_modes"));
  EXPECT_EQ(many.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(many.status().message(), HasSubstr("plugin returned 7 modes, [1, 6] requested"));
}

TEST(ProcessPredictorTest, ThreadStartedBeforeTheSandboxIsFilteredToo) {
  auto result = RunOnce(FaultOptions(Isolation::kProcess, "thread_write"));
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(result.status().message(), HasSubstr("thread open denied"));
  EXPECT_THAT(result.status().message(), HasSubstr("thread socket denied"));
}

TEST(ProcessPredictorTest, SandboxShieldsTheHostAndTheFileSystem) {
  auto result = RunOnce(FaultOptions(Isolation::kProcess, "attack_host"));
  ASSERT_EQ(result.status().code(), absl::StatusCode::kInternal) << result.status();
  const std::string report(result.status().message());
  // Each call below would succeed (signal 0, read-only queries) or fail with ENOENT / EINVAL
  // (a missing path, zero io_uring entries) without the filter: EPERM can come only from it.
  for (const char* denied :
       {"kill(host): EPERM", "kill(group): EPERM", "tgkill(host): EPERM", "process_vm_readv: EPERM",
        "pidfd_open: EPERM", "prlimit(host): EPERM", "ptrace: EPERM", "io_uring_setup: EPERM",
        "mknod: EPERM", "utimensat: EPERM", "setxattr: EPERM", "fchmodat2: EPERM",
        "openat2: ENOSYS", "kill(self): allowed", "prlimit(self): allowed"}) {
    EXPECT_THAT(report, HasSubstr(denied));
  }
}

TEST(ProcessPredictorTest, RequestsBeyondTheBoundsOrWithDuplicatesAreInvalidArgument) {
  auto predictor = OpenPlugin(FaultOptions(Isolation::kProcess, "none"));
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  predictor::PredictRequest twice = MarginalRequest();
  twice.output_agents = {0, 1, 0};
  auto duplicate = (*predictor)->Predict(MakeTestScene(), twice);
  EXPECT_EQ(duplicate.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(duplicate.status().message(), HasSubstr("output_agents[2] = 0 is listed twice"));
  predictor::PredictRequest long_horizon = MarginalRequest();
  long_horizon.horizon_steps = (1 << 20) + 1;
  auto steps = (*predictor)->Predict(MakeTestScene(), long_horizon);
  EXPECT_EQ(steps.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(steps.status().message(), HasSubstr("horizon_steps = 1048577 outside [1, 1048576]"));
  predictor::PredictRequest many_modes = MarginalRequest();
  many_modes.num_modes = 1 << 19;
  many_modes.output_agents = {0, 1, 2};
  // 2^19 modes x 3 agents = 1572864 > 2^20.
  auto product = (*predictor)->Predict(MakeTestScene(), many_modes);
  EXPECT_EQ(product.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(product.status().message(), HasSubstr("is too large"));
  // The worker is untouched by requests the host refused.
  EXPECT_TRUE((*predictor)->Predict(MakeTestScene(), MarginalRequest()).ok());
}

TEST(ProcessPredictorTest, ConfigTooLongForOneMessageIsInvalidArgument) {
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "none");
  options.config_json = std::string(70000, ' ');
  auto opened = OpenPlugin(options);
  EXPECT_EQ(opened.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(opened.status().message(), HasSubstr("config_json of 70000 bytes is too long"));
}

TEST(ProcessPredictorTest, BadOutputsAreInvalidArgumentWithReason) {
  auto nan = RunOnce(FaultOptions(Isolation::kProcess, "nan"));
  EXPECT_EQ(nan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(nan.status().message(), HasSubstr("x = nan at mode 0"));
  auto shape = RunOnce(FaultOptions(Isolation::kProcess, "wrong_shape"));
  EXPECT_EQ(shape.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(shape.status().message(),
              HasSubstr("scene 'scene-abc': plugin returned 0 agents, 1 requested"));
  auto probs = RunOnce(FaultOptions(Isolation::kProcess, "bad_probs"));
  EXPECT_EQ(probs.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(probs.status().message(), HasSubstr("probabilities sum to 0.5"));
}

TEST(ProcessPredictorTest, ThrowIsInternalWithTheMessage) {
  auto result = RunOnce(FaultOptions(Isolation::kProcess, "throw"));
  EXPECT_EQ(result.status().code(), absl::StatusCode::kInternal);
  EXPECT_THAT(result.status().message(), HasSubstr("fault: thrown on purpose"));
}

TEST(ProcessPredictorTest, CrashedWorkerIsRestarted) {
  auto opened = OpenPluginPredictor(FaultOptions(Isolation::kProcess, "crash", /*at_scene=*/1));
  ASSERT_TRUE(opened.ok()) << opened.status();
  PluginPredictor& predictor = **opened;
  // Call 0 is before at_scene; call 1 crashes; call 2 runs on a new worker, whose call 0 is fine.
  EXPECT_TRUE(predictor.Predict(MakeTestScene(), MarginalRequest()).ok());
  EXPECT_EQ(predictor.Predict(MakeTestScene(), MarginalRequest()).status().code(),
            absl::StatusCode::kAborted);
  EXPECT_TRUE(predictor.Predict(MakeTestScene(), MarginalRequest()).ok());
  EXPECT_EQ(predictor.stats().restarts, 1);
}

TEST(ProcessPredictorTest, TooManyRestartsMakeThePredictorUnavailable) {
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "crash");
  options.max_restarts = 2;
  auto opened = OpenPluginPredictor(options);
  ASSERT_TRUE(opened.ok()) << opened.status();
  // The first worker and two restarted ones crash; the fourth call would need a third restart.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ((*opened)->Predict(MakeTestScene(), MarginalRequest()).status().code(),
              absl::StatusCode::kAborted)
        << i;
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ((*opened)->Predict(MakeTestScene(), MarginalRequest()).status().code(),
              absl::StatusCode::kUnavailable);
  }
  EXPECT_EQ((*opened)->stats().restarts, 2);
}

TEST(ProcessPredictorTest, SlowWithinTheDeadlineSucceeds) {
  PluginHostOptions options = FaultOptions(Isolation::kProcess, "slow", 0, /*sleep_ms=*/50);
  options.deadline = absl::Seconds(2);
  EXPECT_TRUE(RunOnce(options).ok());
}

TEST(ProcessPredictorTest, SandboxDeniesWritingFilesAndSockets) {
  auto write = RunOnce(FaultOptions(Isolation::kProcess, "write_file"));
  EXPECT_THAT(write.status().message(), HasSubstr("write_file denied"));
  auto socket = RunOnce(FaultOptions(Isolation::kProcess, "open_socket"));
  EXPECT_THAT(socket.status().message(), HasSubstr("open_socket denied"));
}

TEST(ProcessPredictorTest, SimAgentsGetEqualProbabilities) {
  auto predictor = OpenPlugin(FaultOptions(Isolation::kProcess, "none"));
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  predictor::PredictRequest request = MarginalRequest();
  request.task = homogenize::Task::kSimAgents;
  request.num_modes = 4;
  request.output_agents = {2, 0, 1};
  auto prediction = (*predictor)->Predict(MakeTestScene(), request);
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  EXPECT_EQ(prediction->num_modes, 4);
  EXPECT_EQ(prediction->probabilities, std::vector<double>(4, 0.25));
  // Slot 0 is agent 2: current (6, 0), velocity (3, -1), heading 0.2; step 1 is 0.2 s ahead.
  EXPECT_NEAR(prediction->x(3, 0, 1), 6.6, 1e-12);
  EXPECT_NEAR(prediction->y(3, 0, 1), -0.2, 1e-12);
}

TEST(ProcessPredictorTest, SharedMemoryGrowsForALargeScene) {
  auto predictor = OpenPlugin(FaultOptions(Isolation::kProcess, "none"));
  ASSERT_TRUE(predictor.ok()) << predictor.status();
  // 3000 agents x 50 steps: 3000 * 50 * 41 bytes = 6.15 MB, beyond the first 1 MiB region.
  scene::SceneInput large = MakeTestScene("large");
  large.num_history_steps = 50;
  large.agents.clear();
  for (int i = 0; i < 3000; ++i) {
    scene::AgentHistory agent;
    agent.id = i;
    agent.positions = scene::StepPoints::Constant(50, 2, i);
    agent.velocities = scene::StepPoints::Constant(50, 2, 1.0);
    agent.headings = Eigen::VectorXd::Zero(50);
    agent.valid = scene::StepMask::Constant(50, true);
    large.agents.push_back(agent);
  }
  predictor::PredictRequest request = MarginalRequest();
  request.output_agents = {2999};
  ASSERT_TRUE((*predictor)->Predict(MakeTestScene(), MarginalRequest()).ok());
  auto prediction = (*predictor)->Predict(large, request);
  ASSERT_TRUE(prediction.ok()) << prediction.status();
  // Agent 2999 at (2999, 2999) moving (1, 1): step 0 is 0.1 s ahead.
  EXPECT_NEAR(prediction->x(0, 0, 0), 2999.1, 1e-9);
  auto small = (*predictor)->Predict(MakeTestScene(), MarginalRequest());
  ASSERT_TRUE(small.ok());
  EXPECT_NEAR(small->x(0, 0, 0), 4.1, 1e-12);
}

TEST(ProcessPredictorTest, NoFdsOrZombiesAreLeft) {
  const int before = CountOpenFds();
  {
    auto predictor = OpenPlugin(FaultOptions(Isolation::kProcess, "crash", /*at_scene=*/1));
    ASSERT_TRUE(predictor.ok());
    for (int i = 0; i < 3; ++i)
      (*predictor)->Predict(MakeTestScene(), MarginalRequest()).IgnoreError();
  }
  {
    PluginHostOptions options = FaultOptions(Isolation::kProcess, "hang");
    options.deadline = absl::Milliseconds(100);
    auto predictor = OpenPlugin(options);
    ASSERT_TRUE(predictor.ok());
    (*predictor)->Predict(MakeTestScene(), MarginalRequest()).IgnoreError();
    // A live worker at destruction: killed and reaped by the destructor.
    ASSERT_TRUE(OpenPlugin(FaultOptions(Isolation::kProcess, "none")).ok());
  }
  EXPECT_EQ(CountOpenFds(), before);
  errno = 0;
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
}  // namespace trajbench::plugin_host
