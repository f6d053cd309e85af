#include "server/metrics/marginal/displacement_errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace trajbench::metrics {
namespace {

// The upstream A2 fixture (reference/argoverse2.md section 3): ground truth = 10 points at (0, 0).
constexpr int kSteps = 10;

scene::StepPoints ZeroTruth() { return scene::StepPoints::Zero(kSteps, 2); }
scene::StepMask AllValid() { return scene::StepMask::Constant(kSteps, true); }

// Interleaved (x, y) points, stride 2.
std::vector<double> Points(double x_per_step, double y_per_step, double x0 = 0.0, double y0 = 0.0) {
  std::vector<double> values;
  for (int t = 0; t < kSteps; ++t) {
    values.push_back(x0 + x_per_step * t);
    values.push_back(y0 + y_per_step * t);
  }
  return values;
}

TrajectoryView View(const std::vector<double>& values) {
  return TrajectoryView{values.data(), kSteps, 2};
}

TEST(DisplacementErrors, ConstantOffsetGivesSqrtTwo) {
  // Forecast (1, 1) everywhere: every error is |(1, 1)| = sqrt(2).
  const std::vector<double> forecast = Points(0.0, 0.0, 1.0, 1.0);
  EXPECT_NEAR(*AverageDisplacementError(View(forecast), ZeroTruth(), AllValid()), std::sqrt(2.0),
              1e-12);
  EXPECT_NEAR(*FinalDisplacementError(View(forecast), ZeroTruth(), AllValid()), std::sqrt(2.0),
              1e-12);
}

TEST(DisplacementErrors, StraightLineAlongXMatchesUpstream) {
  // Forecast (t, 0): errors 0..9, mean 4.5, last 9.
  const std::vector<double> forecast = Points(1.0, 0.0);
  EXPECT_NEAR(*AverageDisplacementError(View(forecast), ZeroTruth(), AllValid()), 4.5, 1e-12);
  EXPECT_NEAR(*FinalDisplacementError(View(forecast), ZeroTruth(), AllValid()), 9.0, 1e-12);
}

TEST(DisplacementErrors, DiagonalLineMatchesUpstream) {
  // Forecast (t, t): errors t sqrt(2), mean 4.5 sqrt(2) = 6.36396103, last 9 sqrt(2) = 12.7279.
  const std::vector<double> forecast = Points(1.0, 1.0);
  EXPECT_NEAR(*AverageDisplacementError(View(forecast), ZeroTruth(), AllValid()), 6.36396103, 1e-8);
  EXPECT_NEAR(*FinalDisplacementError(View(forecast), ZeroTruth(), AllValid()), 12.7279, 1e-4);
}

TEST(DisplacementErrors, AverageSkipsInvalidSteps) {
  // Forecast (t, 0) with steps 0..4 invalid: mean of 5..9 = 7.
  const std::vector<double> forecast = Points(1.0, 0.0);
  scene::StepMask valid = AllValid();
  valid.head(5) = false;
  EXPECT_NEAR(*AverageDisplacementError(View(forecast), ZeroTruth(), valid), 7.0, 1e-12);
  const ErrorSum sum = ValidErrorSum(View(forecast), ZeroTruth(), valid);
  EXPECT_NEAR(sum.sum, 35.0, 1e-12);  // 5 + 6 + 7 + 8 + 9
  EXPECT_EQ(sum.count, 5);
}

TEST(DisplacementErrors, FinalErrorIsAbsentWhenTheLastStepIsInvalid) {
  const std::vector<double> forecast = Points(1.0, 0.0);
  scene::StepMask valid = AllValid();
  valid(kSteps - 1) = false;
  EXPECT_FALSE(FinalDisplacementError(View(forecast), ZeroTruth(), valid).has_value());
  // Mean of 0..8 = 4.
  EXPECT_NEAR(*AverageDisplacementError(View(forecast), ZeroTruth(), valid), 4.0, 1e-12);
}

TEST(DisplacementErrors, AverageIsAbsentWithoutAValidStep) {
  const std::vector<double> forecast = Points(1.0, 0.0);
  EXPECT_FALSE(AverageDisplacementError(View(forecast), ZeroTruth(),
                                        scene::StepMask::Constant(kSteps, false))
                   .has_value());
}

TEST(DisplacementErrors, StepErrorsAreZeroAtInvalidSteps) {
  const std::vector<double> forecast = Points(1.0, 0.0);
  scene::StepMask valid = AllValid();
  valid(3) = false;
  std::vector<double> errors(kSteps, -1.0);
  StepErrors(View(forecast), ZeroTruth(), valid, errors);
  EXPECT_DOUBLE_EQ(errors[2], 2.0);
  EXPECT_DOUBLE_EQ(errors[3], 0.0);
  EXPECT_DOUBLE_EQ(errors[9], 9.0);
}

TEST(DisplacementErrors, ReadsAPredictionWithStrideThree) {
  // One mode, one agent, 2 steps: (3, 4, h) then (6, 8, h) against the origin -> 5 and 10.
  Prediction prediction;
  prediction.agents = {0};
  prediction.num_modes = 1;
  prediction.num_steps = 2;
  prediction.values = {3.0, 4.0, 0.7, 6.0, 8.0, -0.2};
  prediction.probabilities = {1.0};
  const TrajectoryView view = ModeTrajectory(prediction, 0, 0);
  const scene::StepPoints truth = scene::StepPoints::Zero(2, 2);
  const scene::StepMask valid = scene::StepMask::Constant(2, true);
  EXPECT_NEAR(*AverageDisplacementError(view, truth, valid), 7.5, 1e-12);
  EXPECT_NEAR(*FinalDisplacementError(view, truth, valid), 10.0, 1e-12);
}

TEST(BrierError, UniformSixModesMatchUpstream) {
  // p = 1/6: brier ADE = 4.5 + (5/6)^2, brier FDE = 9 + 0.69444.
  EXPECT_NEAR(BrierError(4.5, 1.0 / 6.0), 4.5 + 25.0 / 36.0, 1e-12);
  EXPECT_NEAR(BrierError(9.0, 1.0 / 6.0), 9.69444, 1e-5);
}

TEST(BrierError, SkewedProbabilitiesMatchUpstream) {
  // p = [0.9, 0.02 x 5] on the (t, 0) forecast: brier FDE [9.01, 9.9604], brier ADE [4.51, 5.4604].
  EXPECT_NEAR(BrierError(9.0, 0.9), 9.01, 1e-12);
  EXPECT_NEAR(BrierError(9.0, 0.02), 9.9604, 1e-12);
  EXPECT_NEAR(BrierError(4.5, 0.9), 4.51, 1e-12);
  EXPECT_NEAR(BrierError(4.5, 0.02), 5.4604, 1e-12);
}

}  // namespace
}  // namespace trajbench::metrics
