// One observed trajectory as the empirical Bayes analysis sees it (thesis 3.3-3.4): timestamps and
// global positions, plus, for a non-ego agent, the ego pose at every step (the polar noise model
// needs the agent-ego geometry). Ego trajectories leave the ego fields empty.
#ifndef TRAJBENCH_DATASETS_ANALYSIS_ANALYSIS_TRAJECTORY_H_
#define TRAJBENCH_DATASETS_ANALYSIS_ANALYSIS_TRAJECTORY_H_

#include <Eigen/Core>
#include <vector>

namespace trajbench::analysis {

// Which observation-noise model applies (thesis 3.4.2).
enum class NoiseModelKind {
  kEgo,    // global covariance [[sigma_diag^2, sigma_cov], [sigma_cov, sigma_diag^2]]
  kPolar,  // non-ego lidar model (sigma_psi, b0, b1, b2, sigma_c) from the ego pose
};

struct AnalysisTrajectory {
  std::vector<double> times;                   // s, strictly increasing
  std::vector<Eigen::Vector2d> positions;      // m, global frame
  std::vector<Eigen::Vector2d> ego_positions;  // m, global; kPolar only
  std::vector<double> ego_headings;            // rad, global; kPolar only
};

}  // namespace trajbench::analysis

#endif  // TRAJBENCH_DATASETS_ANALYSIS_ANALYSIS_TRAJECTORY_H_
