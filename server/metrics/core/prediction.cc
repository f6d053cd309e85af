#include "server/metrics/core/prediction.h"

#include <cmath>
#include <string>
#include <unordered_set>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

constexpr const char* kChannelNames[kPredictionChannels] = {"x", "y", "heading"};

std::string AgentLabel(const scene::SceneInput& input, int agent_index) {
  return absl::StrCat("agent ", agent_index, " (id ", input.agents[agent_index].id, ")");
}

absl::Status Invalid(const scene::SceneInput& input, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrCat("scene ", input.scene_id, ": prediction ", what));
}

}  // namespace

absl::Status ValidatePrediction(const scene::SceneInput& input, const Prediction& prediction,
                                const PredictionRequirements& requirements) {
  if (prediction.num_modes < requirements.min_modes ||
      prediction.num_modes > requirements.max_modes) {
    return Invalid(input, absl::StrCat("has ", prediction.num_modes, " modes, expected ",
                                       requirements.min_modes, " to ", requirements.max_modes));
  }
  if (prediction.num_steps != requirements.num_steps) {
    return Invalid(input, absl::StrCat("has ", prediction.num_steps, " steps, expected ",
                                       requirements.num_steps));
  }
  const int num_agents = static_cast<int>(input.agents.size());
  std::unordered_set<int> present;
  for (int agent : prediction.agents) {
    if (agent < 0 || agent >= num_agents) {
      return Invalid(input, absl::StrCat("names agent index ", agent, ", the scene has ",
                                         num_agents, " agents"));
    }
    if (!present.insert(agent).second) {
      return Invalid(input, absl::StrCat("lists ", AgentLabel(input, agent), " twice"));
    }
  }
  for (int agent : requirements.agents) {
    if (agent >= 0 && agent < num_agents && present.count(agent) == 0) {
      return Invalid(input, absl::StrCat("is missing ", AgentLabel(input, agent)));
    }
  }
  const size_t expected_values = static_cast<size_t>(prediction.num_modes) *
                                 prediction.agents.size() *
                                 static_cast<size_t>(prediction.num_steps) * kPredictionChannels;
  if (prediction.values.size() != expected_values) {
    return Invalid(input, absl::StrCat("has ", prediction.values.size(), " values, expected ",
                                       expected_values, " (modes x agents x steps x 3)"));
  }
  if (prediction.probabilities.size() != static_cast<size_t>(prediction.num_modes)) {
    return Invalid(input, absl::StrCat("has ", prediction.probabilities.size(),
                                       " probabilities for ", prediction.num_modes, " modes"));
  }
  for (int m = 0; m < prediction.num_modes; ++m) {
    for (size_t a = 0; a < prediction.agents.size(); ++a) {
      for (int t = 0; t < prediction.num_steps; ++t) {
        const size_t base = prediction.Index(m, static_cast<int>(a), t);
        for (int c = 0; c < kPredictionChannels; ++c) {
          const double v = prediction.values[base + c];
          if (!std::isfinite(v)) {
            return Invalid(input, absl::StrCat("value ", kChannelNames[c], " = ", v, " at mode ", m,
                                               ", ", AgentLabel(input, prediction.agents[a]),
                                               ", step ", t, " is not finite"));
          }
        }
      }
    }
  }
  double sum = 0.0;
  for (int m = 0; m < prediction.num_modes; ++m) {
    const double p = prediction.probabilities[m];
    if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
      return Invalid(
          input, absl::StrCat("probability of mode ", m, " = ", p, " is not a number in [0, 1]"));
    }
    sum += p;
  }
  if (requirements.probabilities_sum_to_one &&
      std::abs(sum - 1.0) > requirements.probability_tolerance) {
    return Invalid(input, absl::StrCat("probabilities sum to ", sum, ", not 1 (tolerance ",
                                       requirements.probability_tolerance, ")"));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::metrics
