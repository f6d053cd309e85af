#include "server/eval/scene_scoring.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "datasets/scene/status_macros.h"
#include "server/metrics/marginal/diversity.h"
#include "server/metrics/marginal/joint_metrics.h"
#include "server/metrics/marginal/marginal_metrics.h"
#include "server/metrics/marginal/stationary_postprocess.h"
#include "server/metrics/realism/scene_realism.h"
#include "server/metrics/realism/sim_agents_inputs.h"

namespace trajbench::eval {

absl::StatusOr<metrics::SceneMetrics> ScoreScenePrediction(const scene::Scene& scene,
                                                           metrics::Prediction prediction,
                                                           const SceneScoringOptions& options) {
  std::optional<metrics::PostprocessReport> report;
  if (options.stationary_postprocess) {
    TRAJBENCH_ASSIGN_OR_RETURN(report,
                               metrics::ApplyStationaryPostprocess(scene.input, &prediction));
  }
  metrics::SceneMetrics row;
  switch (options.task) {
    case homogenize::Task::kMarginal: {
      metrics::MarginalOptions marginal;
      marginal.miss_threshold = options.miss_threshold;
      TRAJBENCH_ASSIGN_OR_RETURN(row, metrics::ScoreMarginal(scene, prediction, marginal));
      break;
    }
    case homogenize::Task::kJoint: {
      metrics::JointOptions joint;
      joint.miss_threshold = options.miss_threshold;
      TRAJBENCH_ASSIGN_OR_RETURN(row, metrics::ScoreJoint(scene, prediction, joint));
      break;
    }
    case homogenize::Task::kSimAgents: {
      TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SimAgentsLog log,
                                 metrics::SimAgentsLogFromScene(scene));
      TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SimAgentsRollouts rollouts,
                                 metrics::RolloutsFromPrediction(scene.input, prediction, log));
      TRAJBENCH_ASSIGN_OR_RETURN(const metrics::SceneRealism realism,
                                 metrics::ScoreSceneRealism(log, rollouts, *options.realism));
      row = metrics::RealismToSceneMetrics(realism);
      std::vector<int> evaluated_slots;
      for (int agent : scene.truth.evaluated_agents) {
        const auto slot = std::find(prediction.agents.begin(), prediction.agents.end(), agent);
        if (slot != prediction.agents.end()) {
          evaluated_slots.push_back(static_cast<int>(slot - prediction.agents.begin()));
        }
      }
      if (const std::optional<double> diversity =
              metrics::FinalPositionDiversity(prediction, evaluated_slots)) {
        row.Set("diversity", *diversity);
      }
      break;
    }
  }
  row.scene_id = scene.input.scene_id;
  if (report) metrics::RecordPostprocess(*report, &row);
  return row;
}

}  // namespace trajbench::eval
