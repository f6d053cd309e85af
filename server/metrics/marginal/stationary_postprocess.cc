#include "server/metrics/marginal/stationary_postprocess.h"

#include <Eigen/Core>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::metrics {
namespace {

absl::Status CheckHistoryShapes(const scene::SceneInput& input) {
  if (!std::isfinite(input.dt) || input.dt <= 0.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene ", input.scene_id, ": dt = ", input.dt, " is not finite and > 0"));
  }
  for (size_t i = 0; i < input.agents.size(); ++i) {
    const scene::AgentHistory& agent = input.agents[i];
    const int n = input.num_history_steps;
    if (agent.positions.rows() != n || agent.headings.size() != n || agent.valid.size() != n) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene ", input.scene_id, ": agent ", i, " (id ", agent.id,
                       ") history arrays do not have num_history_steps = ", n, " rows"));
    }
  }
  return absl::OkStatus();
}

// The last valid history row, or -1.
int LastObservedRow(const scene::AgentHistory& agent) {
  for (int row = static_cast<int>(agent.valid.size()) - 1; row >= 0; --row) {
    if (agent.valid(row)) return row;
  }
  return -1;
}

}  // namespace

absl::StatusOr<PostprocessReport> ApplyStationaryPostprocess(const scene::SceneInput& input,
                                                             Prediction* prediction,
                                                             const PostprocessOptions& options) {
  PredictionRequirements requirements;
  requirements.num_steps = prediction->num_steps;
  requirements.min_modes = 0;
  requirements.probabilities_sum_to_one = false;
  TRAJBENCH_RETURN_IF_ERROR(ValidatePrediction(input, *prediction, requirements));
  TRAJBENCH_RETURN_IF_ERROR(CheckHistoryShapes(input));

  PostprocessReport report;
  const int num_slots = static_cast<int>(prediction->agents.size());
  const int num_steps = prediction->num_steps;
  report.agent_modes = prediction->num_modes * num_slots;
  for (int slot = 0; slot < num_slots; ++slot) {
    const scene::AgentHistory& agent = input.agents[prediction->agents[slot]];
    const int row = LastObservedRow(agent);
    if (row < 0 || num_steps == 0) {
      report.skipped += prediction->num_modes;
      continue;
    }
    const Eigen::Vector2d observed = agent.positions.row(row).transpose();
    const double observed_heading = agent.headings(row);
    // Time from the last observed row (t = (row - H + 1) dt) to the first future step (t = dt).
    const double first_gap = (input.num_history_steps - row) * input.dt;
    for (int mode = 0; mode < prediction->num_modes; ++mode) {
      double* values = prediction->values.data() + prediction->Index(mode, slot, 0);
      const auto position = [&](int t) {
        return Eigen::Vector2d(values[t * kPredictionChannels],
                               values[t * kPredictionChannels + 1]);
      };
      if ((position(num_steps - 1) - observed).norm() < options.min_displacement) {
        for (int t = 0; t < num_steps; ++t) {
          values[t * kPredictionChannels] = observed.x();
          values[t * kPredictionChannels + 1] = observed.y();
          values[t * kPredictionChannels + 2] = observed_heading;
        }
        ++report.frozen;
        continue;
      }
      Eigen::Vector2d previous = observed;
      double heading = observed_heading;
      for (int t = 0; t < num_steps; ++t) {
        const Eigen::Vector2d current = position(t);
        const Eigen::Vector2d velocity = (current - previous) / (t == 0 ? first_gap : input.dt);
        if (velocity.norm() >= options.min_speed) heading = std::atan2(velocity.y(), velocity.x());
        values[t * kPredictionChannels + 2] = heading;
        previous = current;
      }
    }
  }
  return report;
}

void RecordPostprocess(const PostprocessReport& report, SceneMetrics* metrics) {
  if (report.agent_modes == 0) return;
  metrics->SetRatio("postprocess.frozen_fraction", report.frozen, report.agent_modes);
}

}  // namespace trajbench::metrics
