#include "datasets/synthetic/signal_plan.h"

#include <cmath>

namespace trajbench::synthetic {

SignalPlan::SignalPlan(int num_arms, Rng& rng) {
  double cycle = 0.0;
  for (int k = 0; k < num_arms; ++k) {
    green_.push_back(rng.Uniform(6.0, 14.0));
    cycle += green_.back() + kYellow + kAllRed;
  }
  offset_ = rng.Uniform(0.0, cycle);
}

Light SignalPlan::LightAt(int arm, double t) const {
  if (green_.empty()) return Light::kGreen;
  double cycle = 0.0;
  for (double g : green_) cycle += g + kYellow + kAllRed;
  double phase = std::fmod(t + offset_, cycle);
  if (phase < 0) phase += cycle;
  for (int k = 0; k < static_cast<int>(green_.size()); ++k) {
    if (phase < green_[k] + kYellow + kAllRed) {
      if (k != arm) return Light::kRed;
      if (phase < green_[k]) return Light::kGreen;
      return phase < green_[k] + kYellow ? Light::kYellow : Light::kRed;
    }
    phase -= green_[k] + kYellow + kAllRed;
  }
  return Light::kRed;
}

}  // namespace trajbench::synthetic
