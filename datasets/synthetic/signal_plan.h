// The junction's signal timing: each arm in turn gets a protected phase (green, then yellow, then
// all red), so that vehicles of different arms never share the junction. Arms of a bend are always
// green. The same plan drives the traffic model and the WO dynamic map states.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_SIGNAL_PLAN_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_SIGNAL_PLAN_H_

#include <vector>

#include "datasets/synthetic/random.h"

namespace trajbench::synthetic {

enum class Light { kGreen, kYellow, kRed };

class SignalPlan {
 public:
  inline static constexpr double kYellow = 3.0;  // [s]
  inline static constexpr double kAllRed = 3.0;  // [s]

  // Always green for every arm.
  SignalPlan() = default;
  // Random green durations per arm and a random phase offset.
  SignalPlan(int num_arms, Rng& rng);

  // The light of `arm` at time t [s] (any real t; the plan is periodic).
  Light LightAt(int arm, double t) const;

 private:
  std::vector<double> green_;
  double offset_ = 0.0;
};

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_SIGNAL_PLAN_H_
