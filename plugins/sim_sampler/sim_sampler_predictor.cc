#include "plugins/sim_sampler/sim_sampler_predictor.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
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
#include "plugins/sim_sampler/random_stream.h"

namespace trajbench::baselines {
namespace {

constexpr char kName[] = "sim_sampler";
constexpr int kMaxPaths = 4;
constexpr double kMaxSpeedFactor = 1.5;
constexpr double kMinSpeedFactor = 0.5;
constexpr double kSearchMargin = 5.0;             // metres
constexpr double kMaxRecoveryAcceleration = 3.0;  // m/s^2
constexpr double kLateralBand = 2.0;              // metres
constexpr double kMinHeadingSpeed = 0.5;          // m/s
constexpr int kRolloutInfoModes = 32;
constexpr int kMaxAgents = 4096;

double SafeGap(int agent_type) {
  switch (agent_type) {
    case TRAJBENCH_AGENT_PEDESTRIAN:
      return 1.0;
    case TRAJBENCH_AGENT_CYCLIST:
      return 3.0;
    case TRAJBENCH_AGENT_BUS:
      return 9.0;
    default:
      return 6.0;
  }
}

struct AgentPlan {
  AgentState state;
  std::vector<CandidatePath> paths;
  std::vector<double> path_probabilities;
};

// What one agent does in one rollout.
struct AgentRollout {
  const CandidatePath* path = nullptr;  // null: constant velocity
  double speed_factor = 1.0;
  double lateral_target = 0.0;
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // constant-velocity direction
  Eigen::Vector2d forward = Eigen::Vector2d::UnitX();    // line of motion at `position`
  double travelled = 0.0;
  double speed = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double heading = 0.0;
};

size_t DrawIndex(const std::vector<double>& probabilities, double u) {
  double cumulative = 0.0;
  for (size_t i = 0; i < probabilities.size(); ++i) {
    cumulative += probabilities[i];
    if (u < cumulative) return i;
  }
  return probabilities.size() - 1;
}

// The agents' positions at the start of a step, sorted by x, for the collision check: an agent
// only looks at the others whose x lies within its reach. Non-finite positions are left out (they
// cannot bind anyone).
class PositionIndex {
 public:
  void Build(const std::vector<AgentRollout>& rollout) {
    by_x_.clear();
    for (size_t slot = 0; slot < rollout.size(); ++slot) {
      const Eigen::Vector2d& p = rollout[slot].position;
      if (p.allFinite()) by_x_.push_back({p.x(), static_cast<int>(slot)});
    }
    std::sort(by_x_.begin(), by_x_.end());
  }

  // Calls visit(slot) for every indexed agent with x in [x - reach, x + reach].
  template <typename Visit>
  void ForEachNear(double x, double reach, Visit visit) const {
    auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair<double, int>{x - reach, -1});
    for (; it != by_x_.end() && it->first <= x + reach; ++it) visit(it->second);
  }

 private:
  std::vector<std::pair<double, int>> by_x_;
};

}  // namespace

SimSamplerPredictor::SimSamplerPredictor(const std::string& config_json) {
  const nlohmann::json config =
      ParseConfig(kName, config_json, {"speed_factor_sigma", "lateral_sigma", "heading_sigma"});
  speed_factor_sigma_ =
      ConfigDouble(kName, config, "speed_factor_sigma", speed_factor_sigma_, 0.0, 1.0);
  lateral_sigma_ = ConfigDouble(kName, config, "lateral_sigma", lateral_sigma_, 0.0, 3.0);
  heading_sigma_ = ConfigDouble(kName, config, "heading_sigma", heading_sigma_, 0.0, 1.0);
}

plugin::Info SimSamplerPredictor::Describe() const {
  return BaselineInfo(kName, TRAJBENCH_TASK_SIM_AGENTS, kRolloutInfoModes);
}

void SimSamplerPredictor::Predict(const plugin::Scene& scene, const plugin::Request& request,
                                  plugin::Output& output) {
  CheckRequest(kName, TRAJBENCH_TASK_SIM_AGENTS, scene, request, output);
  const int num_rollouts = request.num_modes();
  output.SetNumModes(num_rollouts);
  const double dt = request.dt();
  const int steps = request.horizon_steps();
  const auto agents = request.output_agents();
  const int num_agents = static_cast<int>(agents.size());
  if (num_agents > kMaxAgents) {
    throw plugin::Error(TRAJBENCH_UNSUPPORTED,
                        std::string(kName) + ": scene " + std::string(scene.id()) + ": " +
                            std::to_string(num_agents) + " output agents, more than the " +
                            std::to_string(kMaxAgents) + " supported");
  }
  for (int r = 0; r < num_rollouts; ++r) output.SetProbability(r, 1.0 / num_rollouts);
  if (num_agents == 0) return;

  const LaneGraph graph = LaneGraph::FromScene(scene);
  std::vector<AgentPlan> plans(num_agents);
  for (int slot = 0; slot < num_agents; ++slot) {
    AgentPlan& plan = plans[slot];
    plan.state = CurrentState(scene, agents[slot]);
    const double horizon = steps * dt - plan.state.time;
    const double reach = DampedTravel(kMaxSpeedFactor * plan.state.speed,
                                      plan.state.longitudinal_acceleration, horizon) +
                         kSearchMargin;
    plan.paths = FindCandidatePaths(graph, plan.state, reach, kMaxPaths);
    std::vector<double> log_weights;
    for (const CandidatePath& path : plan.paths) log_weights.push_back(path.log_plausibility);
    plan.path_probabilities = SoftmaxOfLogWeights(log_weights);
  }

  // The host's seed already differs per scene, so it is used as given.
  const uint64_t seed = request.seed();
  std::vector<AgentRollout> rollout(num_agents);
  std::vector<double> advances(num_agents);  // per slot, for the step being computed
  PositionIndex index;
  for (int r = 0; r < num_rollouts; ++r) {
    const uint64_t rollout_seed = DeriveSeed(seed, static_cast<uint64_t>(r));
    for (int slot = 0; slot < num_agents; ++slot) {
      const AgentPlan& plan = plans[slot];
      AgentRollout& agent = rollout[slot];
      RandomStream random(DeriveSeed(rollout_seed, static_cast<uint64_t>(slot)));
      const double u_path = random.Uniform();
      const double n_speed = random.Normal();
      const double n_lateral = random.Normal();
      const double n_heading = random.Normal();
      agent = AgentRollout{};
      agent.speed_factor =
          std::clamp(1.0 + speed_factor_sigma_ * n_speed, kMinSpeedFactor, kMaxSpeedFactor);
      agent.speed = agent.speed_factor * plan.state.speed;
      agent.position = plan.state.position;
      agent.heading = plan.state.heading;
      if (!plan.paths.empty()) {
        agent.path = &plan.paths[DrawIndex(plan.path_probabilities, u_path)];
        agent.lateral_target = lateral_sigma_ * n_lateral;
        const double tangent = agent.path->path.At(agent.path->start_s).heading;
        agent.forward = Eigen::Vector2d(std::cos(tangent), std::sin(tangent));
      } else {
        const double direction =
            (plan.state.speed > 0.0 ? std::atan2(plan.state.velocity.y(), plan.state.velocity.x())
                                    : plan.state.heading) +
            heading_sigma_ * n_heading;
        agent.direction = Eigen::Vector2d(std::cos(direction), std::sin(direction));
        agent.forward = agent.direction;
      }
    }
    for (int step = 0; step < steps; ++step) {
      index.Build(rollout);
      for (int slot = 0; slot < num_agents; ++slot) {
        const AgentPlan& plan = plans[slot];
        const AgentRollout& agent = rollout[slot];
        const double elapsed = (step + 1) * dt - plan.state.time;
        const double duration = step == 0 ? elapsed : dt;
        const double desired_speed = DampedSpeed(agent.speed_factor * plan.state.speed,
                                                 plan.state.longitudinal_acceleration, elapsed);
        const double speed =
            std::min(desired_speed, agent.speed + kMaxRecoveryAcceleration * duration);
        double advance = speed * duration;
        const Eigen::Vector2d forward = agent.forward;
        const double gap = SafeGap(plan.state.type);
        const double reach = advance + gap + kLateralBand;
        index.ForEachNear(agent.position.x(), reach, [&](int other) {
          if (other == slot) return;
          const Eigen::Vector2d relative = rollout[other].position - agent.position;
          // Only an agent closer than advance + gap along the line, within the band, can bind.
          if (std::abs(relative.y()) > reach) return;
          const double longitudinal = relative.dot(forward);
          if (longitudinal <= 0.0) return;
          const double lateral = std::abs(forward.x() * relative.y() - forward.y() * relative.x());
          if (lateral >= kLateralBand) return;
          advance = std::min(advance, std::max(0.0, longitudinal - gap));
        });
        advances[slot] = advance;
      }
      // Every agent checked the others' positions at the start of the step; now all move.
      for (int slot = 0; slot < num_agents; ++slot) {
        const AgentPlan& plan = plans[slot];
        AgentRollout& agent = rollout[slot];
        const double advance = advances[slot];
        const double elapsed = (step + 1) * dt - plan.state.time;
        const double duration = step == 0 ? elapsed : dt;
        agent.travelled += advance;
        const double step_speed = advance / duration;
        agent.speed = std::isfinite(step_speed) ? step_speed : agent.speed;
        Eigen::Vector2d next;
        if (agent.path == nullptr) {
          next = agent.position + advance * agent.direction;
        } else {
          const double decay = std::exp(-elapsed / kLateralTimeConstant);
          const double lateral = agent.path->lateral * decay + agent.lateral_target * (1.0 - decay);
          const PathPose pose = PoseOnPath(*agent.path, agent.travelled, lateral);
          next = Eigen::Vector2d(pose.x, pose.y);
          agent.forward = Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading));
        }
        const Eigen::Vector2d motion = next - agent.position;
        if (agent.speed >= kMinHeadingSpeed && motion.norm() > 0.0) {
          agent.heading = std::atan2(motion.y(), motion.x());
        }
        agent.position = next;
        output.Set(r, slot, step, next.x(), next.y(), agent.heading);
      }
    }
  }
  for (int slot = 0; slot < num_agents; ++slot) {
    HoldWhereNotFinite(output, slot, plans[slot].state.position, plans[slot].state.heading);
  }
}

}  // namespace trajbench::baselines

TRAJBENCH_EXPORT_PLUGIN(trajbench::baselines::SimSamplerPredictor)
