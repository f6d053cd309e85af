#include "datasets/synthetic/signal_plan.h"

#include <gtest/gtest.h>

namespace trajbench::synthetic {
namespace {

TEST(SignalPlanTest, DefaultPlanIsAlwaysGreen) {
  const SignalPlan plan;
  EXPECT_EQ(plan.LightAt(0, -3.0), Light::kGreen);
  EXPECT_EQ(plan.LightAt(2, 100.0), Light::kGreen);
}

TEST(SignalPlanTest, PhasesAreProtectedAndCycle) {
  Rng rng(8);
  const SignalPlan plan(4, rng);
  int green_steps[4] = {0, 0, 0, 0};
  // Over 0.1 s steps: at most one arm is not red, each arm gets green, yellow lasts 3 s per cycle.
  for (int step = 0; step < 20000; ++step) {
    const double t = step * 0.1;
    int open = 0;
    for (int arm = 0; arm < 4; ++arm) {
      const Light light = plan.LightAt(arm, t);
      open += light != Light::kRed ? 1 : 0;
      green_steps[arm] += light == Light::kGreen ? 1 : 0;
    }
    EXPECT_LE(open, 1) << "t = " << t;
  }
  for (int arm = 0; arm < 4; ++arm) EXPECT_GT(green_steps[arm], 0);
  // Each yellow lasts SignalPlan::kYellow = 3 s and is followed by kAllRed = 3 s with every arm
  // red: runs of 30 steps of 0.1 s (one more or less where the phase boundary falls).
  int yellow_run = 0;
  int runs = 0;
  // Start where arm 1 is not yellow, so that the first run is complete.
  int first = 0;
  while (plan.LightAt(1, first * 0.1) == Light::kYellow) ++first;
  for (int step = first; step < 20000; ++step) {
    const double t = step * 0.1;
    if (plan.LightAt(1, t) == Light::kYellow) {
      ++yellow_run;
      continue;
    }
    if (yellow_run > 0) {
      EXPECT_NEAR(yellow_run, 30, 1);
      int all_red = 0;
      while (all_red < 100) {
        bool red = true;
        for (int arm = 0; arm < 4; ++arm)
          red = red && plan.LightAt(arm, (step + all_red) * 0.1) == Light::kRed;
        if (!red) break;
        ++all_red;
      }
      EXPECT_NEAR(all_red, 30, 1);
      yellow_run = 0;
      ++runs;
    }
  }
  EXPECT_GT(runs, 10);
}

}  // namespace
}  // namespace trajbench::synthetic
