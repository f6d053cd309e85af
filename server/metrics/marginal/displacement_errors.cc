#include "server/metrics/marginal/displacement_errors.h"

namespace trajbench::metrics {

TrajectoryView ModeTrajectory(const Prediction& prediction, int mode, int agent_slot) {
  return TrajectoryView{prediction.values.data() + prediction.Index(mode, agent_slot, 0),
                        prediction.num_steps, kPredictionChannels};
}

void StepErrors(const TrajectoryView& predicted, const scene::StepPoints& truth,
                const scene::StepMask& valid, std::span<double> errors) {
  for (int t = 0; t < predicted.num_steps; ++t) {
    errors[t] = valid(t) ? (predicted.Position(t) - truth.row(t).transpose()).norm() : 0.0;
  }
}

ErrorSum ValidErrorSum(const TrajectoryView& predicted, const scene::StepPoints& truth,
                       const scene::StepMask& valid) {
  ErrorSum total;
  for (int t = 0; t < predicted.num_steps; ++t) {
    if (!valid(t)) continue;
    total.sum += (predicted.Position(t) - truth.row(t).transpose()).norm();
    ++total.count;
  }
  return total;
}

std::optional<double> AverageDisplacementError(const TrajectoryView& predicted,
                                               const scene::StepPoints& truth,
                                               const scene::StepMask& valid) {
  const ErrorSum total = ValidErrorSum(predicted, truth, valid);
  if (total.count == 0) return std::nullopt;
  return total.sum / total.count;
}

std::optional<double> FinalDisplacementError(const TrajectoryView& predicted,
                                             const scene::StepPoints& truth,
                                             const scene::StepMask& valid) {
  const int last = predicted.num_steps - 1;
  if (last < 0 || !valid(last)) return std::nullopt;
  return (predicted.Position(last) - truth.row(last).transpose()).norm();
}

double BrierError(double error, double probability) {
  const double miss = 1.0 - probability;
  return error + miss * miss;
}

}  // namespace trajbench::metrics
