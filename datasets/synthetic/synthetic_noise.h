// Observation noise of the synthetic sensor, in the thesis' models (3.4.2): the ego position is
// observed with the global covariance EgoPositionCovariance(ego); a non-ego agent's position with
// NonEgoPositionCovariance(polar model, agent, ego, ego heading) of the polar lidar model, scaled
// per agent type. The noise is white (independent per step and agent) and zero-mean.
//
// Per-type scaling: `non_ego` is the model of vehicles; pedestrians and cyclists use it scaled by
// the ratio of the thesis' sigma_c of that type to the vehicle's sigma_c of the same dataset
// (standard deviations scale by k, b0 / b1 / b2 by k^2). Every other type uses `non_ego` as is.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_SYNTHETIC_NOISE_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_SYNTHETIC_NOISE_H_

#include <Eigen/Core>

#include "datasets/poly/observation_noise.h"
#include "datasets/scene/agent_type.h"
#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/random.h"

namespace trajbench::synthetic {

struct SyntheticNoise {
  poly::EgoNoise ego;
  poly::PolarNoise non_ego;
};

// The thesis table values of the dataset the domain mimics: ThesisEgoNoise and the vehicle row of
// ThesisNonEgoNoise.
SyntheticNoise DefaultNoise(Domain domain);

// The standard-deviation scale of `type` relative to vehicles (1 for every type but pedestrian and
// cyclist).
double TypeNoiseScale(Domain domain, scene::AgentType type);

// `noise` with standard deviations scaled by `scale` (variances by scale^2).
poly::PolarNoise ScalePolarNoise(const poly::PolarNoise& noise, double scale);

// A zero-mean draw with the given 2x2 covariance (Cholesky factor; a covariance that is not
// positive definite, e.g. all zero, gives the zero vector).
Eigen::Vector2d SampleGaussian2(const Eigen::Matrix2d& covariance, Rng& rng);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_SYNTHETIC_NOISE_H_
