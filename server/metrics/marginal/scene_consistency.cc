#include "server/metrics/marginal/scene_consistency.h"

namespace trajbench::metrics {
namespace {

bool CollidesInMode(const Prediction& prediction, int mode, int slot, double limit_squared) {
  const int num_slots = static_cast<int>(prediction.agents.size());
  for (int t = 0; t < prediction.num_steps; ++t) {
    const double x = prediction.x(mode, slot, t);
    const double y = prediction.y(mode, slot, t);
    for (int other = 0; other < num_slots; ++other) {
      if (other == slot) continue;
      const double dx = prediction.x(mode, other, t) - x;
      const double dy = prediction.y(mode, other, t) - y;
      if (dx * dx + dy * dy < limit_squared) return true;
    }
  }
  return false;
}

}  // namespace

PairCount CountCollisions(const Prediction& prediction, std::span<const int> modes,
                          std::span<const int> agent_slots, double collision_distance) {
  PairCount count;
  const double limit_squared = collision_distance * collision_distance;
  for (int mode : modes) {
    for (int slot : agent_slots) {
      ++count.pairs;
      if (CollidesInMode(prediction, mode, slot, limit_squared)) ++count.hits;
    }
  }
  return count;
}

}  // namespace trajbench::metrics
