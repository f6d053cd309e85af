// Observation-noise models of thesis 3.4.2: the ego model (global covariance with sigma_diag and
// sigma_cov) and the non-ego polar lidar model (sigma_psi, range-dependent radial variance
// b0 + b1 r + b2 r^2, isotropic residual sigma_c, rotated by the ego heading), plus the values the
// thesis estimated for A2 and WO (table "Estimated observation noise", T' = 5 s).
#ifndef TRAJBENCH_DATASETS_POLY_OBSERVATION_NOISE_H_
#define TRAJBENCH_DATASETS_POLY_OBSERVATION_NOISE_H_

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "datasets/scene/agent_type.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::poly {

struct EgoNoise {
  double sigma_diag = 0.0;  // [m]
  double sigma_cov = 0.0;   // [m^2], off-diagonal covariance
};

struct PolarNoise {
  double sigma_psi = 0.0;  // angular standard deviation [rad]
  double b0 = 0.0;         // [m^2]
  double b1 = 0.0;         // [m]
  double b2 = 0.0;         // [1]
  double sigma_c = 0.0;    // isotropic residual standard deviation [m]

  // sigma_r^2(r) = b0 + b1 r + b2 r^2.
  double RadialVariance(double range) const { return b0 + b1 * range + b2 * range * range; }
};

// [[sigma_diag^2, sigma_cov], [sigma_cov, sigma_diag^2]] in global coordinates.
Eigen::Matrix2d EgoPositionCovariance(const EgoNoise& noise);

// Global covariance of a non-ego agent's position observed from the ego pose: the polar covariance
// diag(sigma_psi^2, sigma_r^2) mapped to the ego frame at bearing psi and range r, plus
// sigma_c^2 I, rotated by ego_heading. At range 0 only sigma_c^2 I remains.
Eigen::Matrix2d NonEgoPositionCovariance(const PolarNoise& noise, const Eigen::Vector2d& agent,
                                         const Eigen::Vector2d& ego, double ego_heading);

// Non-negative (b0, b1, b2) whose radial standard deviation best matches sigma_r at three ranges
// in the least-squares sense on variances (the thesis reports sigma_r at 10, 20 and 40 m rather
// than b). Errors on non-positive or repeated ranges.
absl::StatusOr<PolarNoise> PolarNoiseFromRangeSigmas(double sigma_psi, double sigma_c,
                                                     const Eigen::Vector3d& ranges,
                                                     const Eigen::Vector3d& sigma_r);

// The thesis' estimates for the ego vehicle of each dataset.
EgoNoise ThesisEgoNoise(scene::DatasetId dataset);

// The thesis' estimates for non-ego vehicles, cyclists and pedestrians of each dataset. Types the
// thesis did not analyse use: bus and motorcyclist -> vehicle, every other type -> vehicle too (the
// noisiest tracked class, a conservative choice).
PolarNoise ThesisNonEgoNoise(scene::DatasetId dataset, scene::AgentType type);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_OBSERVATION_NOISE_H_
