#include "plugins/lane_follow/lane_follow_predictor.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "plugins/baseline_common/agent_state.h"
#include "plugins/baseline_common/baseline_info.h"
#include "plugins/baseline_common/candidate_paths.h"
#include "plugins/baseline_common/config.h"
#include "plugins/baseline_common/finite_output.h"
#include "plugins/baseline_common/lane_graph.h"
#include "plugins/baseline_common/path_motion.h"
#include "plugins/baseline_common/probabilities.h"
#include "plugins/baseline_common/request_checks.h"

namespace trajbench::baselines {
namespace {

constexpr char kName[] = "lane_follow";
constexpr uint32_t kTasks = TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT;
constexpr int kMaxModes = 16;
constexpr double kSpeedStep = 0.25;
constexpr double kMaxSpeedFactor = 1.5;
constexpr double kSearchMargin = 5.0;  // metres of path beyond the reachable distance

struct Hypothesis {
  const CandidatePath* path;  // null: constant velocity
  double speed_factor;
  double log_weight;
};

// Speed factors in the order they are used: 1, 0.75, 1.25, 0.5, 1.5, 0.25, 1.75, ...
double SpeedFactor(int variant) {
  const int k = (variant + 1) / 2;
  const double sign = variant % 2 == 1 ? -1.0 : 1.0;
  return std::max(0.0, 1.0 + sign * kSpeedStep * k);
}

double SpeedLogWeight(double factor) { return -0.5 * std::pow((factor - 1.0) / kSpeedStep, 2); }

std::vector<Hypothesis> Hypotheses(const std::vector<CandidatePath>& paths, int num_modes) {
  std::vector<Hypothesis> hypotheses;
  for (int variant = 0; static_cast<int>(hypotheses.size()) < num_modes; ++variant) {
    const double factor = SpeedFactor(variant);
    if (paths.empty()) {
      hypotheses.push_back({nullptr, factor, SpeedLogWeight(factor)});
      continue;
    }
    for (const CandidatePath& path : paths) {
      if (static_cast<int>(hypotheses.size()) >= num_modes) break;
      hypotheses.push_back({&path, factor, path.log_plausibility + SpeedLogWeight(factor)});
    }
  }
  std::stable_sort(
      hypotheses.begin(), hypotheses.end(),
      [](const Hypothesis& a, const Hypothesis& b) { return a.log_weight > b.log_weight; });
  return hypotheses;
}

}  // namespace

LaneFollowPredictor::LaneFollowPredictor(const std::string& config_json) {
  const nlohmann::json config = ParseConfig(kName, config_json, {"modes"});
  modes_ = ConfigInt(kName, config, "modes", modes_, 1, kMaxModes);
}

plugin::Info LaneFollowPredictor::Describe() const { return BaselineInfo(kName, kTasks, modes_); }

void LaneFollowPredictor::Predict(const plugin::Scene& scene, const plugin::Request& request,
                                  plugin::Output& output) {
  CheckRequest(kName, kTasks, scene, request, output);
  const int num_modes = std::min({modes_, request.num_modes(), output.mode_capacity()});
  output.SetNumModes(num_modes);
  const LaneGraph graph = LaneGraph::FromScene(scene);
  const auto agents = request.output_agents();
  const double dt = request.dt();
  const int steps = request.horizon_steps();
  std::vector<double> mode_probability(num_modes, 0.0);
  for (size_t slot = 0; slot < agents.size(); ++slot) {
    const AgentState state = CurrentState(scene, agents[slot]);
    const double horizon = steps * dt - state.time;
    const double reach =
        DampedTravel(kMaxSpeedFactor * state.speed, state.longitudinal_acceleration, horizon) +
        kSearchMargin;
    const std::vector<CandidatePath> paths = FindCandidatePaths(graph, state, reach, num_modes);
    const std::vector<Hypothesis> hypotheses = Hypotheses(paths, num_modes);
    std::vector<double> log_weights;
    for (const Hypothesis& h : hypotheses) log_weights.push_back(h.log_weight);
    const std::vector<double> probabilities = SoftmaxOfLogWeights(log_weights);
    for (int mode = 0; mode < num_modes; ++mode) {
      const Hypothesis& h = hypotheses[mode];
      mode_probability[mode] += probabilities[mode] / agents.size();
      for (int step = 0; step < steps; ++step) {
        const double elapsed = (step + 1) * dt - state.time;
        if (h.path == nullptr) {
          const Eigen::Vector2d p = state.position + h.speed_factor * state.velocity * elapsed;
          output.Set(mode, static_cast<int>(slot), step, p.x(), p.y(), state.heading);
          continue;
        }
        const double travelled =
            DampedTravel(h.speed_factor * state.speed, state.longitudinal_acceleration, elapsed);
        const PathPose pose =
            PoseOnPath(*h.path, travelled, DecayedLateral(h.path->lateral, elapsed));
        output.Set(mode, static_cast<int>(slot), step, pose.x, pose.y, pose.heading);
      }
    }
    HoldWhereNotFinite(output, static_cast<int>(slot), state.position, state.heading);
  }
  double total = 0.0;
  for (double p : mode_probability) total += p;
  for (int mode = 0; mode < num_modes; ++mode) {
    output.SetProbability(mode, total > 0.0 ? mode_probability[mode] / total : 1.0 / num_modes);
  }
}

}  // namespace trajbench::baselines

TRAJBENCH_EXPORT_PLUGIN(trajbench::baselines::LaneFollowPredictor)
