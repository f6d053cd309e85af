// Trajectories drawn from a known empirical-Bayes model, for parameter-recovery tests, benchmarks
// and checks by users: control points omega ~ N(0, Sigma_w) relative to a random start, positions
// c(tau_t) observed at 10 Hz (or dt) with white noise of the ego or the polar model. For the polar
// model the ego starts at a random range from the agent and drives straight at a random speed;
// its heading is its direction of travel. Deterministic in the seed.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_SAMPLER_H_
#define TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_SAMPLER_H_

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "datasets/analysis/analysis_trajectory.h"
#include "datasets/poly/observation_noise.h"

namespace trajbench::analysis {

struct TrajectorySamplerOptions {
  int degree = 5;
  // 2N x 2N prior covariance over omega in axis order (x of w_1..w_N, then y).
  Eigen::MatrixXd prior_covariance_axis_order;
  NoiseModelKind kind = NoiseModelKind::kEgo;
  poly::EgoNoise ego;
  poly::PolarNoise polar;
  int steps = 51;
  double dt = 0.1;              // s
  double min_range = 5.0;       // m, polar: initial ego-agent distance
  double max_range = 60.0;      // m
  double max_ego_speed = 10.0;  // m/s
  uint64_t seed = 1;
};

std::vector<AnalysisTrajectory> SampleTrajectories(const TrajectorySamplerOptions& options,
                                                   int count);

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_TRAJECTORY_SAMPLER_H_
