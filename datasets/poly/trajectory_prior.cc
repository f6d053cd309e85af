#include "datasets/poly/trajectory_prior.h"

#include "datasets/poly/bernstein.h"

namespace trajbench::poly {

Eigen::MatrixXd KinematicTrajectoryPrior(int degree, double duration,
                                         const KinematicPriorOptions& options) {
  const int free = degree;
  Eigen::VectorXd velocity(free);
  Eigen::VectorXd acceleration(free);
  for (int n = 1; n <= degree; ++n) {
    velocity(n - 1) = duration * n / degree;
    acceleration(n - 1) =
        degree >= 2 ? 0.5 * duration * duration * Binomial(n, 2) / Binomial(degree, 2) : 0.0;
  }
  const Eigen::MatrixXd per_axis =
      options.sigma_velocity * options.sigma_velocity * velocity * velocity.transpose() +
      options.sigma_acceleration * options.sigma_acceleration * acceleration *
          acceleration.transpose() +
      options.sigma_control_point * options.sigma_control_point *
          Eigen::MatrixXd::Identity(free, free);
  Eigen::MatrixXd prior = Eigen::MatrixXd::Zero(2 * free, 2 * free);
  for (int i = 0; i < free; ++i) {
    for (int j = 0; j < free; ++j) {
      prior(2 * i, 2 * j) = per_axis(i, j);
      prior(2 * i + 1, 2 * j + 1) = per_axis(i, j);
    }
  }
  return prior;
}

}  // namespace trajbench::poly
