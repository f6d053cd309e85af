#include "server/metrics/marginal/diversity.h"

#include <Eigen/Core>

namespace trajbench::metrics {

std::optional<double> FinalPositionDiversity(const Prediction& prediction,
                                             std::span<const int> agent_slots) {
  const int num_modes = prediction.num_modes;
  const int last = prediction.num_steps - 1;
  if (num_modes < 2 || last < 0 || agent_slots.empty()) return std::nullopt;
  const double num_pairs = 0.5 * num_modes * (num_modes - 1);
  double sum_over_agents = 0.0;
  for (int slot : agent_slots) {
    double sum_over_pairs = 0.0;
    for (int i = 0; i < num_modes; ++i) {
      const Eigen::Vector2d a(prediction.x(i, slot, last), prediction.y(i, slot, last));
      for (int j = i + 1; j < num_modes; ++j) {
        const Eigen::Vector2d b(prediction.x(j, slot, last), prediction.y(j, slot, last));
        sum_over_pairs += (a - b).norm();
      }
    }
    sum_over_agents += sum_over_pairs / num_pairs;
  }
  return sum_over_agents / static_cast<double>(agent_slots.size());
}

}  // namespace trajbench::metrics
