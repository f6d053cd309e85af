// Prediction: what a predictor returns for one scene, the input of every metric.
//
// A prediction holds `num_modes` modes of `agents.size()` agents over `num_steps` future steps;
// each step is (x, y, heading) in the scene's map frame (metres, radians), row j being t = (j + 1)
// dt as in SceneTruth. Modes are agent modes for a marginal prediction (one agent), scene modes
// for a joint prediction (every agent moves together in a mode) and rollouts for sim agents.
// `probabilities` has one entry per mode; sim-agents rollouts carry equal probabilities.
#ifndef TRAJBENCH_SERVER_METRICS_CORE_PREDICTION_H_
#define TRAJBENCH_SERVER_METRICS_CORE_PREDICTION_H_

#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/scene.h"

namespace trajbench::metrics {

inline constexpr int kPredictionChannels = 3;  // x, y, heading

struct Prediction {
  std::vector<int> agents;  // indices into SceneInput::agents, in output order
  int num_modes = 0;
  int num_steps = 0;
  // num_modes * agents.size() * num_steps * kPredictionChannels values, at Index(m, a, t).
  std::vector<double> values;
  std::vector<double> probabilities;  // num_modes

  size_t Index(int mode, int agent, int step) const {
    return ((static_cast<size_t>(mode) * agents.size() + static_cast<size_t>(agent)) *
                static_cast<size_t>(num_steps) +
            static_cast<size_t>(step)) *
           kPredictionChannels;
  }
  double x(int mode, int agent, int step) const { return values[Index(mode, agent, step)]; }
  double y(int mode, int agent, int step) const { return values[Index(mode, agent, step) + 1]; }
  double heading(int mode, int agent, int step) const {
    return values[Index(mode, agent, step) + 2];
  }
};

// What a metric requires of a prediction.
struct PredictionRequirements {
  int num_steps = 0;        // exact
  int min_modes = 1;        // inclusive
  int max_modes = 1 << 20;  // inclusive
  std::vector<int> agents;  // agent indices that must be present (others may be too)
  bool probabilities_sum_to_one = true;
  double probability_tolerance = 1e-3;  // |sum - 1| allowed
};

// Checks `prediction` against `input` and `requirements`: mode count in range, num_steps exact,
// values and probabilities of the promised sizes, agent indices in range and unique, every
// required agent present, every value finite, probabilities finite, in [0, 1] and (when
// required) summing to 1. InvalidArgument otherwise; the message names the scene id and, for a
// bad value, the mode, the agent (index and id) and the step — or the missing agent.
absl::Status ValidatePrediction(const scene::SceneInput& input, const Prediction& prediction,
                                const PredictionRequirements& requirements);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_CORE_PREDICTION_H_
