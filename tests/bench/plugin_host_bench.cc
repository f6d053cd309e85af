// Per-scene round trip through the plugin host with the fault plugin in mode "none" (a trivial
// constant-velocity answer, so the figure is the host's overhead): in-process vs a sandboxed
// worker process. The scene is built by hand at a realistic size: 60 agents x 50 history steps
// with history curves, 150 map elements x 20 points with 4 pieces each; the request is a marginal
// prediction of one agent, 6 modes x 60 steps. Target: process - inprocess < 100 us per scene.
// Needs TRAJBENCH_FAULT_PLUGIN_PATH and TRAJBENCH_PLUGIN_WORKER_PATH (compile definitions).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

#include "server/plugin_host/plugin_host.h"

namespace trajbench::plugin_host {
namespace {

constexpr int kAgents = 60;
constexpr int kHistorySteps = 50;
constexpr int kMapElements = 150;
constexpr int kMapPoints = 20;
constexpr int kPiecesPerElement = 4;

scene::SceneInput MakeBenchScene() {
  scene::SceneInput input;
  input.scene_id = "bench-scene";
  input.dt = 0.1;
  input.current_step = kHistorySteps - 1;
  input.num_history_steps = kHistorySteps;
  for (int a = 0; a < kAgents; ++a) {
    scene::AgentHistory agent;
    agent.id = 1000 + a;
    agent.positions.resize(kHistorySteps, 2);
    agent.velocities = scene::StepPoints::Constant(kHistorySteps, 2, 1.5);
    agent.headings = Eigen::VectorXd::Constant(kHistorySteps, 0.7);
    agent.valid = scene::StepMask::Constant(kHistorySteps, true);
    for (int t = 0; t < kHistorySteps; ++t) {
      agent.positions(t, 0) = a + 0.15 * t;
      agent.positions(t, 1) = -a + 0.15 * t;
    }
    agent.history_curve.control_points = scene::ControlPoints::Constant(6, 2, 0.5 * a);
    agent.history_curve.s0 = -(kHistorySteps - 1) * input.dt;
    agent.history_curve.s1 = 0.0;
    input.agents.push_back(agent);
  }
  input.target_agents = {0};
  for (int e = 0; e < kMapElements; ++e) {
    scene::MapElement element;
    element.id = e;
    element.type = scene::MapElementType::kVehicleLane;
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < kMapPoints; ++i) points.emplace_back(e, 2.0 * i);
    element.polyline = scene::Polyline(std::move(points));
    for (int p = 0; p < kPiecesPerElement; ++p) {
      scene::BernsteinPiece piece;
      piece.control_points = scene::ControlPoints::Constant(4, 2, e + p);
      piece.s0 = 10.0 * p;
      piece.s1 = 10.0 * (p + 1);
      element.pieces.push_back(piece);
    }
    input.map.push_back(element);
  }
  return input;
}

void BM_PluginRoundTrip(benchmark::State& state) {
  PluginHostOptions options;
  options.library_path = TRAJBENCH_FAULT_PLUGIN_PATH;
  options.worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  options.config_json = R"({"mode": "none"})";
  options.isolation = state.range(0) == 0 ? Isolation::kInProcess : Isolation::kProcess;
  auto predictor = OpenPlugin(options);
  if (!predictor.ok()) {
    state.SkipWithError(std::string(predictor.status().message()).c_str());
    return;
  }
  const scene::SceneInput input = MakeBenchScene();
  predictor::PredictRequest request;
  request.task = homogenize::Task::kMarginal;
  request.horizon_steps = 60;
  request.num_modes = 6;
  request.output_agents = {0};
  for (auto _ : state) {
    auto prediction = (*predictor)->Predict(input, request);
    if (!prediction.ok()) {
      state.SkipWithError(std::string(prediction.status().message()).c_str());
      return;
    }
    benchmark::DoNotOptimize(prediction->values.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(options.isolation == Isolation::kInProcess ? "inprocess" : "process");
}
BENCHMARK(BM_PluginRoundTrip)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace trajbench::plugin_host
