#include "datasets/analysis/type2_parameters.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace trajbench::analysis {
namespace {

constexpr double kSmallestLogValue = -30.0;

double SafeLog(double value) { return value > 0 ? std::log(value) : kSmallestLogValue; }

}  // namespace

int PriorParameterCount(int degree) {
  const int size = 2 * degree;
  return size * (size + 1) / 2;
}

int NoiseParameterCount(NoiseModelKind kind) { return kind == NoiseModelKind::kEgo ? 2 : 5; }

Type2Parameters EncodeType2Parameters(int degree, NoiseModelKind kind,
                                      const Eigen::MatrixXd& prior_covariance_axis_order,
                                      const poly::EgoNoise& ego, const poly::PolarNoise& polar) {
  Type2Parameters parameters;
  parameters.degree = degree;
  parameters.kind = kind;
  parameters.values.resize(PriorParameterCount(degree) + NoiseParameterCount(kind));
  const Eigen::MatrixXd factor = prior_covariance_axis_order.llt().matrixL();
  const int size = 2 * degree;
  int next = 0;
  for (int column = 0; column < size; ++column) {
    for (int row = column; row < size; ++row) {
      parameters.values(next++) =
          row == column ? SafeLog(factor(row, column)) : factor(row, column);
    }
  }
  if (kind == NoiseModelKind::kEgo) {
    const double variance = ego.sigma_diag * ego.sigma_diag;
    const double ratio = std::clamp(ego.sigma_cov / variance, -0.999999, 0.999999);
    parameters.values(next++) = SafeLog(ego.sigma_diag);
    parameters.values(next++) = std::atanh(ratio);
  } else {
    parameters.values(next++) = SafeLog(polar.sigma_psi);
    parameters.values(next++) = SafeLog(polar.b0);
    parameters.values(next++) = SafeLog(polar.b1);
    parameters.values(next++) = SafeLog(polar.b2);
    parameters.values(next++) = SafeLog(polar.sigma_c);
  }
  return parameters;
}

Eigen::MatrixXd PriorCholesky(const Type2Parameters& parameters) {
  const int size = 2 * parameters.degree;
  Eigen::MatrixXd factor = Eigen::MatrixXd::Zero(size, size);
  int next = 0;
  for (int column = 0; column < size; ++column) {
    for (int row = column; row < size; ++row) {
      const double value = parameters.values(next++);
      factor(row, column) = row == column ? std::exp(value) : value;
    }
  }
  return factor;
}

Eigen::MatrixXd PriorCovarianceAxisOrder(const Type2Parameters& parameters) {
  const Eigen::MatrixXd factor = PriorCholesky(parameters);
  return factor * factor.transpose();
}

Eigen::MatrixXd PriorCovarianceInterleaved(const Type2Parameters& parameters) {
  const Eigen::MatrixXd axis = PriorCovarianceAxisOrder(parameters);
  const int n = parameters.degree;
  Eigen::MatrixXd interleaved(2 * n, 2 * n);
  for (int i = 0; i < 2 * n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      // Interleaved index 2k + a holds axis a of w_(k+1), stored at a * N + k in axis order.
      interleaved(i, j) = axis((i % 2) * n + i / 2, (j % 2) * n + j / 2);
    }
  }
  return interleaved;
}

poly::EgoNoise DecodeEgoNoise(const Type2Parameters& parameters) {
  const int first = PriorParameterCount(parameters.degree);
  poly::EgoNoise noise;
  if (parameters.kind != NoiseModelKind::kEgo) return noise;
  noise.sigma_diag = std::exp(parameters.values(first));
  noise.sigma_cov = noise.sigma_diag * noise.sigma_diag * std::tanh(parameters.values(first + 1));
  return noise;
}

poly::PolarNoise DecodePolarNoise(const Type2Parameters& parameters) {
  const int first = PriorParameterCount(parameters.degree);
  poly::PolarNoise noise;
  if (parameters.kind != NoiseModelKind::kPolar) return noise;
  noise.sigma_psi = std::exp(parameters.values(first));
  noise.b0 = std::exp(parameters.values(first + 1));
  noise.b1 = std::exp(parameters.values(first + 2));
  noise.b2 = std::exp(parameters.values(first + 3));
  noise.sigma_c = std::exp(parameters.values(first + 4));
  return noise;
}

}  // namespace trajbench::analysis
