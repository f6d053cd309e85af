#include "server/eval/evaluator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "server/eval/scene_request.h"
#include "server/metrics/stats/scene_subsets.h"
#include "tests/unit/eval/eval_fixtures.h"

namespace trajbench::eval {
namespace {

using ::testing::HasSubstr;
using testing::ShiftingPredictor;
using testing::StraightScene;
using testing::WriteCache;

std::string TempPath(const std::string& name) { return testing::UniqueTempPath(name); }

std::vector<scene::Scene> Scenes(const std::string& prefix, int count) {
  std::vector<scene::Scene> scenes;
  for (int i = 0; i < count; ++i) {
    scenes.push_back(StraightScene(prefix + std::to_string(i), 10.0 * i));
  }
  return scenes;
}

ShiftingPredictor::Offset Constant(double metres) {
  return [metres](const std::string&, int) { return metres; };
}

class EvaluatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenes_ = Scenes("scene-", 4);
    path_ = WriteCache(TempPath("eval_marginal.tbscache"), homogenize::Task::kMarginal, scenes_);
  }
  void TearDown() override { std::remove(path_.c_str()); }

  std::vector<scene::Scene> scenes_;
  std::string path_;
};

// The prediction is the truth: every displacement is 0, so no final error exceeds 2 m.
TEST_F(EvaluatorTest, PerfectPredictorScoresZero) {
  ShiftingPredictor perfect(scenes_, Constant(0.0));
  absl::StatusOr<EvalResult> result = Evaluate(path_, perfect, EvalOptions{});
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->scenes, 4);
  EXPECT_EQ(result->failed_scenes, 0);
  EXPECT_EQ(result->task, homogenize::Task::kMarginal);
  EXPECT_EQ(result->horizon_steps, testing::kFuture);
  EXPECT_DOUBLE_EQ(result->metrics.at("minADE6"), 0.0);
  EXPECT_DOUBLE_EQ(result->metrics.at("minFDE6"), 0.0);
  EXPECT_DOUBLE_EQ(result->metrics.at("MR6"), 0.0);
  EXPECT_DOUBLE_EQ(result->metrics.at("failed_fraction"), 0.0);
  EXPECT_EQ(result->per_scene.size(), 4);
  EXPECT_EQ(result->predict_ms.size(), 4u);
  EXPECT_TRUE(result->stationary_postprocess);
  // The agents move 6 m (> 1 m), so the post-processing freezes nothing.
  EXPECT_DOUBLE_EQ(result->metrics.at("postprocess.frozen_fraction"), 0.0);
}

// Every mode 3 m to the side at every step: each error is 3 m, so ADE = FDE = 3 and 3 > 2 misses.
TEST_F(EvaluatorTest, LateralOffsetOfThreeMetres) {
  ShiftingPredictor shifted(scenes_, Constant(3.0));
  absl::StatusOr<EvalResult> result = Evaluate(path_, shifted, EvalOptions{});
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_NEAR(result->metrics.at("minADE6"), 3.0, 1e-12);
  EXPECT_NEAR(result->metrics.at("minFDE6"), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(result->metrics.at("MR6"), 1.0);
  // Every scene has the same value, so every bootstrap replicate is 3.
  EXPECT_NEAR(result->ci95.at("minFDE6").first, 3.0, 1e-12);
  EXPECT_NEAR(result->ci95.at("minFDE6").second, 3.0, 1e-12);
}

TEST_F(EvaluatorTest, FailPolicyStopsAtTheFirstFailingScene) {
  ShiftingPredictor failing(
      scenes_, Constant(0.0),
      {{"scene-2", absl::AbortedError("worker killed by signal 11 (SIGSEGV)")}});
  absl::StatusOr<EvalResult> result = Evaluate(path_, failing, EvalOptions{});
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), absl::StatusCode::kAborted);
  EXPECT_EQ(std::string(result.status().message()),
            "scene 'scene-2': worker killed by signal 11 (SIGSEGV)");
}

TEST_F(EvaluatorTest, CountPolicyRecordsExactlyTheFailingScenes) {
  ShiftingPredictor failing(scenes_, Constant(3.0),
                            {{"scene-3", absl::DeadlineExceededError("took 11 s")},
                             {"scene-1", absl::InvalidArgumentError("NaN at step 2")}});
  EvalOptions options;
  options.policy = FailurePolicy::kCountFailed;
  absl::StatusOr<EvalResult> result = Evaluate(path_, failing, options);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->scenes, 4);
  EXPECT_EQ(result->failed_scenes, 2);
  ASSERT_EQ(result->failures.size(), 2u);
  EXPECT_EQ(result->failures[0].scene_id, "scene-1");
  EXPECT_EQ(result->failures[0].code, absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(result->failures[0].reason, HasSubstr("NaN at step 2"));
  EXPECT_EQ(result->failures[1].scene_id, "scene-3");
  EXPECT_EQ(result->failures[1].code, absl::StatusCode::kDeadlineExceeded);
  // The two others are scored: 3 m off each.
  EXPECT_EQ(result->per_scene.size(), 2);
  EXPECT_TRUE(result->per_scene.Contains("scene-0"));
  EXPECT_TRUE(result->per_scene.Contains("scene-2"));
  EXPECT_NEAR(result->metrics.at("minFDE6"), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(result->metrics.at("failed_fraction"), 0.5);  // 2 of 4
}

TEST_F(EvaluatorTest, CountPolicyStopsBeyondMaxFailures) {
  ShiftingPredictor failing(scenes_, Constant(0.0),
                            {{"scene-1", absl::InternalError("model error")},
                             {"scene-2", absl::InternalError("model error")}});
  EvalOptions options;
  options.policy = FailurePolicy::kCountFailed;
  options.max_failures = 1;
  const absl::Status status = Evaluate(path_, failing, options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kAborted);
  EXPECT_THAT(std::string(status.message()), HasSubstr("scene 'scene-2'"));
}

TEST_F(EvaluatorTest, UnavailableStopsUnderCountPolicy) {
  ShiftingPredictor failing(scenes_, Constant(0.0),
                            {{"scene-1", absl::UnavailableError("too many worker restarts")}});
  EvalOptions options;
  options.policy = FailurePolicy::kCountFailed;
  const absl::Status status = Evaluate(path_, failing, options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kUnavailable);
  EXPECT_THAT(std::string(status.message()), HasSubstr("scene 'scene-1'"));
}

// Offset (j + 1) m at future step j. Cut to 3 steps: FDE = 3 m (step 3), ADE = (1 + 2 + 3) / 3 = 2;
// the full 6 steps give FDE = 6 m.
TEST_F(EvaluatorTest, ShorterHorizonTruncatesTheTruth) {
  ShiftingPredictor growing(scenes_, [](const std::string&, int step) { return step + 1.0; });
  EvalOptions options;
  options.horizon_steps = 3;
  absl::StatusOr<EvalResult> result = Evaluate(path_, growing, options);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->horizon_steps, 3);
  EXPECT_NEAR(result->metrics.at("minFDE6"), 3.0, 1e-12);
  EXPECT_NEAR(result->metrics.at("minADE6"), 2.0, 1e-12);
  absl::StatusOr<EvalResult> full = Evaluate(path_, growing, EvalOptions{});
  ASSERT_TRUE(full.ok()) << full.status();
  EXPECT_NEAR(full->metrics.at("minFDE6"), 6.0, 1e-12);
}

TEST_F(EvaluatorTest, LongerHorizonIsRefused) {
  ShiftingPredictor perfect(scenes_, Constant(0.0));
  EvalOptions options;
  options.horizon_steps = testing::kFuture + 1;
  const absl::Status status = Evaluate(path_, perfect, options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("horizon 7 steps"));
}

TEST_F(EvaluatorTest, TaskMismatchIsRefused) {
  ShiftingPredictor perfect(scenes_, Constant(0.0));
  EvalOptions options;
  options.task = homogenize::Task::kJoint;
  const absl::Status status = Evaluate(path_, perfect, options).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("does not match the task marginal"));
}

// 10 scenes: round(10 / 5) = 2 are predicted, the same two for the same seed, and they are the
// ones SelectR20P picks from the ids.
TEST(EvaluatorSubsetTest, R20PPicksAFifthDeterministically) {
  const std::vector<scene::Scene> scenes = Scenes("s", 10);
  const std::string path =
      WriteCache(TempPath("eval_r20p.tbscache"), homogenize::Task::kMarginal, scenes);
  ShiftingPredictor perfect(scenes, Constant(0.0));
  EvalOptions options;
  options.subset = SubsetKind::kR20P;
  options.seed = 7;
  absl::StatusOr<EvalResult> first = Evaluate(path, perfect, options);
  absl::StatusOr<EvalResult> second = Evaluate(path, perfect, options);
  ASSERT_TRUE(first.ok()) << first.status();
  ASSERT_TRUE(second.ok()) << second.status();
  EXPECT_EQ(first->scenes, 2);
  std::vector<std::string> ids;
  for (const scene::Scene& scene : scenes) ids.push_back(scene.input.scene_id);
  absl::StatusOr<std::vector<std::string>> expected = metrics::SelectR20P(ids, 7);
  ASSERT_TRUE(expected.ok());
  std::vector<std::string> chosen, again;
  for (const auto& [id, row] : first->per_scene.rows()) chosen.push_back(id);
  for (const auto& [id, row] : second->per_scene.rows()) again.push_back(id);
  EXPECT_EQ(chosen, *expected);
  EXPECT_EQ(again, chosen);
  std::remove(path.c_str());
}

// Scene k off by 0.5 k m: the values and intervals must not depend on the worker count.
TEST(EvaluatorThreadsTest, OneAndTwoThreadsAgree) {
  const std::vector<scene::Scene> scenes = Scenes("t", 9);
  const std::string path =
      WriteCache(TempPath("eval_threads.tbscache"), homogenize::Task::kMarginal, scenes);
  ShiftingPredictor varied(
      scenes, [](const std::string& id, int) { return 0.5 * std::stoi(id.substr(1)); });
  EvalOptions options;
  options.seed = 3;
  absl::StatusOr<EvalResult> one = Evaluate(path, varied, options);
  options.threads = 2;
  absl::StatusOr<EvalResult> two = Evaluate(path, varied, options);
  ASSERT_TRUE(one.ok()) << one.status();
  ASSERT_TRUE(two.ok()) << two.status();
  EXPECT_EQ(one->metrics, two->metrics);
  EXPECT_EQ(one->ci95, two->ci95);
  // Mean of 0.5 k over k = 0..8 = 0.5 * 36 / 9 = 2.
  EXPECT_NEAR(one->metrics.at("minFDE6"), 2.0, 1e-12);
  std::remove(path.c_str());
}

// ID scenes 1 m off, OoD scenes 3 m off: delta minFDE6 = 3 - 1 = 2, relative 200 %.
TEST(EvaluatorIdOodTest, DeltasOfTwoRuns) {
  const std::vector<scene::Scene> id_scenes = Scenes("id-", 3);
  const std::vector<scene::Scene> ood_scenes = Scenes("ood-", 3);
  std::vector<scene::Scene> all = id_scenes;
  all.insert(all.end(), ood_scenes.begin(), ood_scenes.end());
  const std::string id_path =
      WriteCache(TempPath("eval_id.tbscache"), homogenize::Task::kMarginal, id_scenes);
  const std::string ood_path =
      WriteCache(TempPath("eval_ood.tbscache"), homogenize::Task::kMarginal, ood_scenes);
  ShiftingPredictor predictor(
      all, [](const std::string& id, int) { return id.rfind("ood-", 0) == 0 ? 3.0 : 1.0; });
  absl::StatusOr<EvalComparison> comparison =
      EvaluateIdOod(id_path, ood_path, predictor, EvalOptions{});
  ASSERT_TRUE(comparison.ok()) << comparison.status();
  const metrics::RobustnessDelta& delta = comparison->delta.at("minFDE6");
  EXPECT_NEAR(delta.id_value, 1.0, 1e-12);
  EXPECT_NEAR(delta.ood_value, 3.0, 1e-12);
  EXPECT_NEAR(delta.absolute, 2.0, 1e-12);
  ASSERT_TRUE(delta.relative_percent.has_value());
  EXPECT_NEAR(*delta.relative_percent, 200.0, 1e-9);
  EXPECT_EQ(comparison->ood.horizon_steps, comparison->id.horizon_steps);
  std::remove(id_path.c_str());
  std::remove(ood_path.c_str());
}

// Two agents moving together; both are targets and evaluated: a perfect joint prediction has
// scene errors 0, one 3 m off on every agent has minSADE6 = minSFDE6 = 3.
TEST(EvaluatorJointTest, ScoresJointScenes) {
  std::vector<scene::Scene> scenes = {StraightScene("j0", 0.0, 2), StraightScene("j1", 20.0, 2)};
  const std::string path =
      WriteCache(TempPath("eval_joint.tbscache"), homogenize::Task::kJoint, scenes);
  ShiftingPredictor shifted(scenes, Constant(3.0));
  absl::StatusOr<EvalResult> result = Evaluate(path, shifted, EvalOptions{});
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_NEAR(result->metrics.at("minSADE6"), 3.0, 1e-12);
  EXPECT_NEAR(result->metrics.at("minSFDE6"), 3.0, 1e-12);
  std::remove(path.c_str());
}

// Sim agents on the C500 subset: with 3 scenes (< 500) every scene whose constant-velocity meta
// metric is finite is chosen; the rollouts are the truth, so every displacement error is 0.
TEST(EvaluatorSimAgentsTest, PerfectRolloutsOnC500) {
  std::vector<scene::Scene> scenes = {StraightScene("c0", 0.0, 2), StraightScene("c1", 20.0, 2),
                                      StraightScene("c2", 40.0, 2)};
  const std::string path =
      WriteCache(TempPath("eval_sim.tbscache"), homogenize::Task::kSimAgents, scenes);
  ShiftingPredictor perfect(scenes, Constant(0.0));
  EvalOptions options;
  options.subset = SubsetKind::kC500;
  options.num_rollouts = 4;
  absl::StatusOr<EvalResult> result = Evaluate(path, perfect, options);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->scenes, 3);
  EXPECT_EQ(result->realism_config, "2024");
  EXPECT_NEAR(result->metrics.at("min_average_displacement_error"), 0.0, 1e-6);
  EXPECT_NEAR(result->metrics.at("average_displacement_error"), 0.0, 1e-6);
  EXPECT_TRUE(result->metrics.count("metametric") > 0);
  // Four identical rollouts: every pair of final positions is 0 m apart.
  EXPECT_NEAR(result->metrics.at("diversity"), 0.0, 1e-12);
  std::remove(path.c_str());
}

// The joint request must cover the evaluated agents: agent 1 evaluated but not a target.
TEST(SceneRequestTest, JointTargetsMustCoverEvaluatedAgents) {
  scene::Scene scene = StraightScene("uncovered", 0.0, 2);
  scene.input.target_agents = {0};
  const absl::Status status =
      BuildPredictRequest(scene, homogenize::Task::kJoint, RequestCounts{}).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("scene 'uncovered': evaluated agent 1"));
}

// Sim agents: the agents valid at the current step, num_modes = rollouts; seed XOR FNV-1a("a"),
// FNV-1a("a") = (14695981039346656037 ^ 0x61) * 1099511628211 mod 2^64 = 0xaf63dc4c8601ec8c.
TEST(SceneRequestTest, SimAgentsRequestAndSeed) {
  scene::Scene scene = StraightScene("a", 0.0, 3);
  scene.input.agents[1].valid[testing::kHistory - 1] = false;
  RequestCounts counts;
  counts.num_rollouts = 32;
  counts.seed = 1;
  absl::StatusOr<predictor::PredictRequest> request =
      BuildPredictRequest(scene, homogenize::Task::kSimAgents, counts);
  ASSERT_TRUE(request.ok()) << request.status();
  EXPECT_EQ(request->output_agents, (std::vector<int>{0, 2}));
  EXPECT_EQ(request->num_modes, 32);
  EXPECT_EQ(SceneIdHash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(request->seed, 0xaf63dc4c8601ec8dULL);
}

// ShiftingPredictor that counts its Predict calls.
class CountingPredictor : public ShiftingPredictor {
 public:
  using ShiftingPredictor::ShiftingPredictor;
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override {
    ++calls;
    return ShiftingPredictor::Predict(input, request);
  }
  std::atomic<int> calls{0};
};

// 1e200 m sideways is finite, but its squared displacement overflows to inf, which the
// accumulator refuses: a scene failure, not an aborted run.
ShiftingPredictor::Offset HugeOn(const std::string& scene_id) {
  return [scene_id](const std::string& id, int) { return id == scene_id ? 1e200 : 3.0; };
}

TEST_F(EvaluatorTest, RowTheAccumulatorRefusesIsCountedAsFailed) {
  ShiftingPredictor huge(scenes_, HugeOn("scene-1"));
  EvalOptions options;
  options.policy = FailurePolicy::kCountFailed;
  absl::StatusOr<EvalResult> result = Evaluate(path_, huge, options);
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(result->failed_scenes, 1);
  ASSERT_EQ(result->failures.size(), 1u);
  EXPECT_EQ(result->failures[0].scene_id, "scene-1");
  EXPECT_THAT(result->failures[0].reason, HasSubstr("scene 'scene-1'"));
  EXPECT_THAT(result->failures[0].reason, HasSubstr("is not finite"));  // the accumulator's refusal
  // The other three are scored, 3 m off each.
  EXPECT_EQ(result->per_scene.size(), 3);
  EXPECT_FALSE(result->per_scene.Contains("scene-1"));
  EXPECT_NEAR(result->metrics.at("minFDE6"), 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(result->metrics.at("failed_fraction"), 0.25);  // 1 of 4
}

TEST_F(EvaluatorTest, RowTheAccumulatorRefusesStopsUnderFailPolicy) {
  ShiftingPredictor huge(scenes_, HugeOn("scene-2"));
  const absl::Status status = Evaluate(path_, huge, EvalOptions{}).status();
  EXPECT_FALSE(status.ok());
  EXPECT_THAT(std::string(status.message()), ::testing::StartsWith("scene 'scene-2'"));
  EXPECT_THAT(std::string(status.message()), HasSubstr("is not finite"));
}

// Every scene is predicted once: one time per call, p50 <= p95, and a call takes some time.
TEST_F(EvaluatorTest, PredictTimesArePercentilesOfTheCalls) {
  CountingPredictor counting(scenes_, Constant(0.0));
  absl::StatusOr<EvalResult> result = Evaluate(path_, counting, EvalOptions{});
  ASSERT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(counting.calls.load(), 4);
  EXPECT_EQ(result->predict_ms.size(), 4u);
  EXPECT_GT(result->predict_ms_p50, 0.0);
  EXPECT_LE(result->predict_ms_p50, result->predict_ms_p95);
  double slowest = 0.0;
  for (const auto& [id, ms] : result->predict_ms) slowest = std::max(slowest, ms);
  EXPECT_EQ(result->predict_ms_p95, slowest);  // nearest rank ceil(0.95 * 4) = 4: the largest
}

// 4 scenes on 2 threads, 1 failing: one call per scene, counts never decrease, the last call is
// (4 done, 1 failed, 4 total).
TEST_F(EvaluatorTest, ProgressCountsAreMonotoneAndEndAtTheTotals) {
  ShiftingPredictor failing(scenes_, Constant(0.0),
                            {{"scene-2", absl::InternalError("model error")}});
  std::mutex mutex;
  std::vector<std::array<int64_t, 3>> calls;
  EvalOptions options;
  options.threads = 2;
  options.policy = FailurePolicy::kCountFailed;
  options.progress = [&](int64_t done, int64_t failed, int64_t total) {
    std::lock_guard<std::mutex> lock(mutex);
    calls.push_back({done, failed, total});
  };
  ASSERT_TRUE(Evaluate(path_, failing, options).ok());
  ASSERT_EQ(calls.size(), 4u);
  for (size_t i = 1; i < calls.size(); ++i) {
    EXPECT_GE(calls[i][0], calls[i - 1][0]);
    EXPECT_GE(calls[i][1], calls[i - 1][1]);
  }
  EXPECT_EQ(calls.back(), (std::array<int64_t, 3>{4, 1, 4}));
}

// ID: 1 of 3 scenes fails (failed_fraction 1/3); OoD: none (0). Delta -1/3, relative -100 %.
TEST(EvaluatorIdOodTest, FailedFractionHasADelta) {
  const std::vector<scene::Scene> id_scenes = Scenes("id-", 3);
  const std::vector<scene::Scene> ood_scenes = Scenes("ood-", 3);
  std::vector<scene::Scene> all = id_scenes;
  all.insert(all.end(), ood_scenes.begin(), ood_scenes.end());
  const std::string id_path =
      WriteCache(TempPath("eval_ff_id.tbscache"), homogenize::Task::kMarginal, id_scenes);
  const std::string ood_path =
      WriteCache(TempPath("eval_ff_ood.tbscache"), homogenize::Task::kMarginal, ood_scenes);
  ShiftingPredictor predictor(all, Constant(1.0), {{"id-1", absl::InternalError("model error")}});
  EvalOptions options;
  options.policy = FailurePolicy::kCountFailed;
  absl::StatusOr<EvalComparison> comparison = EvaluateIdOod(id_path, ood_path, predictor, options);
  ASSERT_TRUE(comparison.ok()) << comparison.status();
  const metrics::RobustnessDelta& delta = comparison->delta.at("failed_fraction");
  EXPECT_DOUBLE_EQ(delta.id_value, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(delta.ood_value, 0.0);
  EXPECT_DOUBLE_EQ(delta.absolute, -1.0 / 3.0);
  ASSERT_TRUE(delta.relative_percent.has_value());
  EXPECT_NEAR(*delta.relative_percent, -100.0, 1e-9);
  std::remove(id_path.c_str());
  std::remove(ood_path.c_str());
}

// Joint scenes of 1 and 3 agents. A scene predicted 3 m off misses every agent (> 2 m), one
// predicted exactly misses none. ID: the 1-agent scene off -> actorMR6 = 1 / (1 + 3) = 0.25
// pooled (the per-scene mean would be (1 + 0) / 2 = 0.5). OoD: the 3-agent scene off -> 3 / 4 =
// 0.75 (mean again 0.5). Pooled delta 0.75 - 0.25 = 0.5, relative 200 %; a per-scene mean would
// give 0.
TEST(EvaluatorIdOodTest, PooledMetricDeltaWeighsByAgents) {
  const std::vector<scene::Scene> id_scenes = {StraightScene("id-small", 0.0, 1),
                                               StraightScene("id-large", 20.0, 3)};
  const std::vector<scene::Scene> ood_scenes = {StraightScene("ood-small", 0.0, 1),
                                                StraightScene("ood-large", 20.0, 3)};
  std::vector<scene::Scene> all = id_scenes;
  all.insert(all.end(), ood_scenes.begin(), ood_scenes.end());
  const std::string id_path =
      WriteCache(TempPath("eval_pool_id.tbscache"), homogenize::Task::kJoint, id_scenes);
  const std::string ood_path =
      WriteCache(TempPath("eval_pool_ood.tbscache"), homogenize::Task::kJoint, ood_scenes);
  ShiftingPredictor predictor(all, [](const std::string& id, int) {
    return id == "id-small" || id == "ood-large" ? 3.0 : 0.0;
  });
  absl::StatusOr<EvalComparison> comparison =
      EvaluateIdOod(id_path, ood_path, predictor, EvalOptions{});
  ASSERT_TRUE(comparison.ok()) << comparison.status();
  const metrics::RobustnessDelta& delta = comparison->delta.at("actorMR6");
  EXPECT_DOUBLE_EQ(delta.id_value, 0.25);
  EXPECT_DOUBLE_EQ(delta.ood_value, 0.75);
  EXPECT_DOUBLE_EQ(delta.absolute, 0.5);
  ASSERT_TRUE(delta.relative_percent.has_value());
  EXPECT_NEAR(*delta.relative_percent, 200.0, 1e-9);
  std::remove(id_path.c_str());
  std::remove(ood_path.c_str());
}

// 5 history + 6 future steps of light states, step s marked by lane id s. Cut to 2 future steps:
// 5 + 2 = 7 entries left, the first seven (lane ids 0..6).
TEST(SceneRequestTest, TruncateHorizonCutsTrafficLights) {
  scene::Scene scene = StraightScene("lights", 0.0);
  for (int s = 0; s < testing::kHistory + testing::kFuture; ++s) {
    scene::TrafficLightState light;
    light.lane_id = s;
    light.state = scene::TrafficSignalState::kUnknown;
    scene.truth.map.traffic_lights.push_back({light});
  }
  ASSERT_TRUE(TruncateHorizon(2, &scene).ok());
  EXPECT_EQ(scene.truth.num_future_steps, 2);
  ASSERT_EQ(scene.truth.map.traffic_lights.size(), 7u);
  for (int s = 0; s < 7; ++s) {
    ASSERT_EQ(scene.truth.map.traffic_lights[static_cast<size_t>(s)].size(), 1u);
    EXPECT_EQ(scene.truth.map.traffic_lights[static_cast<size_t>(s)][0].lane_id, s);
  }
  EXPECT_EQ(scene.truth.agents[0].positions.rows(), 2);
}

}  // namespace
}  // namespace trajbench::eval
