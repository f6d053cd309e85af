#include "datasets/synthetic/synthetic_noise.h"

#include <Eigen/Cholesky>

namespace trajbench::synthetic {

SyntheticNoise DefaultNoise(Domain domain) {
  const scene::DatasetId dataset = DomainDataset(domain);
  return {poly::ThesisEgoNoise(dataset),
          poly::ThesisNonEgoNoise(dataset, scene::AgentType::kVehicle)};
}

double TypeNoiseScale(Domain domain, scene::AgentType type) {
  if (type != scene::AgentType::kPedestrian && type != scene::AgentType::kCyclist) return 1.0;
  const scene::DatasetId dataset = DomainDataset(domain);
  return poly::ThesisNonEgoNoise(dataset, type).sigma_c /
         poly::ThesisNonEgoNoise(dataset, scene::AgentType::kVehicle).sigma_c;
}

poly::PolarNoise ScalePolarNoise(const poly::PolarNoise& noise, double scale) {
  const double variance = scale * scale;
  return {noise.sigma_psi * scale, noise.b0 * variance, noise.b1 * variance, noise.b2 * variance,
          noise.sigma_c * scale};
}

Eigen::Vector2d SampleGaussian2(const Eigen::Matrix2d& covariance, Rng& rng) {
  const double z0 = rng.Normal();
  const double z1 = rng.Normal();
  const Eigen::LLT<Eigen::Matrix2d> llt(covariance);
  if (llt.info() != Eigen::Success) return Eigen::Vector2d::Zero();
  return llt.matrixL() * Eigen::Vector2d(z0, z1);
}

}  // namespace trajbench::synthetic
