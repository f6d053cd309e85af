// Sim Agents realism of one scene (ScoreSceneRealism: features of the log and of 32 rollouts,
// likelihoods, ADE, rates) on (a) the real WO scene with its test submission (50 simulated
// objects x 32 rollouts x 80 steps) when ../shared/data/wo is present, and (b) a synthetic scene
// of 50 objects on a 6-lane road with 300 road-edge segments, 32 rollouts of 80 steps (with 4 and
// with all 50 objects evaluated). Target: <= 50 ms per scene on one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <vector>

#include "datasets/waymo/scenario_file.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "server/metrics/realism/scene_realism.h"
#include "server/metrics/realism/sim_agents_inputs.h"

namespace trajbench::metrics {
namespace {

constexpr char kScenarioFile[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";
constexpr char kSubmissionFile[] = "../shared/data/wo/test_submission.binproto";
constexpr int kObjects = 50;
constexpr int kRollouts = 32;
constexpr int kHistorySteps = 11;
constexpr int kFutureSteps = 80;
constexpr float kLaneWidth = 3.5f;
constexpr int kLanes = 6;

struct Bundle {
  SimAgentsLog log;
  SimAgentsRollouts rollouts;
};

// Objects drive along +x in 6 lanes at 5..15 m/s; the road is bounded by y = -2 (along +x) and
// y = 6 x 3.5 - 2 (along -x), each 150 segments of 4 m. Rollouts add a seeded lateral drift and
// speed change per (rollout, object).
Bundle SyntheticBundle(int num_evaluated, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> speed(5.0f, 15.0f);
  std::uniform_real_distribution<float> start(-150.0f, 150.0f);
  std::normal_distribution<float> drift(0.0f, 0.3f);
  Bundle bundle;
  SimAgentsLog& log = bundle.log;
  log.scenario_id = "synthetic";
  log.current_step = kHistorySteps - 1;
  log.num_future_steps = kFutureSteps;
  const int steps = log.num_steps();
  std::vector<float> speeds;
  for (int o = 0; o < kObjects; ++o) {
    SimAgentsObject object;
    object.id = o;
    object.type = o % 10 == 9 ? scene::AgentType::kPedestrian : scene::AgentType::kVehicle;
    object.evaluated = o < num_evaluated;
    object.length = 4.5f;
    object.width = 2.0f;
    object.height = 1.6f;
    const float v = speed(rng);
    speeds.push_back(v);
    const float x0 = start(rng);
    const float lane_y = kLaneWidth * static_cast<float>(o % kLanes);
    for (int t = 0; t < steps; ++t) {
      object.x.push_back(x0 + v * 0.1f * static_cast<float>(t));
      object.y.push_back(lane_y);
      object.z.push_back(0.8f);
      object.heading.push_back(0.0f);
      object.valid.push_back(t % 37 == 20 ? 0 : 1);
    }
    log.objects.push_back(std::move(object));
  }
  Polyline3f lower, upper;
  for (int i = 0; i <= 150; ++i) {
    const float x = -300.0f + 4.0f * static_cast<float>(i);
    lower.emplace_back(x, -2.0f, 0.0f);
    upper.emplace_back(-x, kLaneWidth * kLanes - 2.0f, 0.0f);
  }
  log.road_edges = {lower, upper};

  SimAgentsRollouts& rollouts = bundle.rollouts;
  rollouts.num_rollouts = kRollouts;
  rollouts.num_objects = kObjects;
  rollouts.num_future_steps = kFutureSteps;
  const size_t values = static_cast<size_t>(kRollouts) * kObjects * kFutureSteps;
  rollouts.x.resize(values);
  rollouts.y.resize(values);
  rollouts.z.resize(values);
  rollouts.heading.resize(values);
  for (int r = 0; r < kRollouts; ++r) {
    for (int o = 0; o < kObjects; ++o) {
      const SimAgentsObject& object = log.objects[static_cast<size_t>(o)];
      const float lateral = drift(rng);
      const float dv = drift(rng);
      const size_t now = static_cast<size_t>(log.current_step);
      for (int t = 0; t < kFutureSteps; ++t) {
        const float time = 0.1f * static_cast<float>(t + 1);
        const size_t i = rollouts.Index(r, o, t);
        rollouts.x[i] = object.x[now] + (speeds[static_cast<size_t>(o)] + dv) * time;
        rollouts.y[i] = object.y[now] + lateral * time;
        rollouts.z[i] = object.z[now];
        rollouts.heading[i] = std::atan2(lateral, speeds[static_cast<size_t>(o)] + dv);
      }
    }
  }
  return bundle;
}

std::optional<Bundle> RealBundle() {
  if (!std::filesystem::exists(kScenarioFile) || !std::filesystem::exists(kSubmissionFile)) {
    return std::nullopt;
  }
  auto scenes = waymo::ReadWoScenarioFile(kScenarioFile);
  auto submission = waymo::ReadSimAgentsSubmission(kSubmissionFile);
  if (!scenes.ok() || scenes->empty() || !submission.ok() ||
      submission->scenario_rollouts.empty()) {
    return std::nullopt;
  }
  auto log = SimAgentsLogFromRawScene(scenes->front(), 10, 80);
  if (!log.ok()) return std::nullopt;
  auto rollouts = RolloutsFromSubmission(submission->scenario_rollouts.front(), *log);
  if (!rollouts.ok()) return std::nullopt;
  return Bundle{*std::move(log), *std::move(rollouts)};
}

void RunScore(benchmark::State& state, const Bundle& bundle, const char* config_name) {
  const RealismConfig config = *RealismConfigByName(config_name);
  for (auto _ : state) {
    absl::StatusOr<SceneRealism> realism = ScoreSceneRealism(bundle.log, bundle.rollouts, config);
    if (!realism.ok()) {
      state.SkipWithError(realism.status().ToString().c_str());
      return;
    }
    benchmark::DoNotOptimize(realism->metametric);
  }
}

void BM_ScoreSceneRealism_RealScene(benchmark::State& state) {
  static const std::optional<Bundle> bundle = RealBundle();
  if (!bundle.has_value()) {
    state.SkipWithError("skipped: ../shared/data/wo scenario / submission absent or unreadable");
    return;
  }
  RunScore(state, *bundle, "2025");
}
BENCHMARK(BM_ScoreSceneRealism_RealScene)->Unit(benchmark::kMillisecond);

void BM_ScoreSceneRealism_Synthetic(benchmark::State& state) {
  const Bundle bundle = SyntheticBundle(static_cast<int>(state.range(0)), 7);
  RunScore(state, bundle, "2025");
}
BENCHMARK(BM_ScoreSceneRealism_Synthetic)->Arg(4)->Arg(kObjects)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace trajbench::metrics
