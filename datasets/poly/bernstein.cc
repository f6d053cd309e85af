#include "datasets/poly/bernstein.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace trajbench::poly {

double Binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  k = std::min(k, n - k);
  double value = 1.0;
  for (int i = 1; i <= k; ++i) value = value * (n - k + i) / i;
  return std::round(value);
}

Eigen::VectorXd BernsteinBasis(int degree, double tau) {
  Eigen::VectorXd phi(degree + 1);
  // Powers of tau and (1 - tau) built by repeated multiplication: exact endpoints, no pow().
  Eigen::VectorXd tau_pow(degree + 1);
  Eigen::VectorXd rest_pow(degree + 1);
  tau_pow(0) = 1.0;
  rest_pow(0) = 1.0;
  for (int i = 1; i <= degree; ++i) {
    tau_pow(i) = tau_pow(i - 1) * tau;
    rest_pow(i) = rest_pow(i - 1) * (1.0 - tau);
  }
  for (int n = 0; n <= degree; ++n) {
    phi(n) = Binomial(degree, n) * rest_pow(degree - n) * tau_pow(n);
  }
  return phi;
}

Eigen::VectorXd BernsteinBasisDerivative(int degree, double tau, int order) {
  Eigen::RowVectorXd row = BernsteinBasis(degree, tau).transpose();
  if (order == 0) return row.transpose();
  const Eigen::MatrixXd derivative = BernsteinDerivative(degree);
  for (int i = 0; i < order; ++i) row = row * derivative;
  return row.transpose();
}

Eigen::MatrixXd BernsteinBasisMatrix(int degree, const Eigen::Ref<const Eigen::VectorXd>& taus) {
  return BernsteinBasisDerivativeMatrix(degree, taus, 0);
}

Eigen::MatrixXd BernsteinBasisDerivativeMatrix(int degree,
                                               const Eigen::Ref<const Eigen::VectorXd>& taus,
                                               int order) {
  Eigen::MatrixXd rows(taus.size(), degree + 1);
  for (Eigen::Index i = 0; i < taus.size(); ++i) {
    rows.row(i) = BernsteinBasis(degree, taus(i)).transpose();
  }
  if (order == 0) return rows;
  const Eigen::MatrixXd derivative = BernsteinDerivative(degree);
  for (int i = 0; i < order; ++i) rows = rows * derivative;
  return rows;
}

Eigen::MatrixXd MonomialToBernstein(int degree) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(degree + 1, degree + 1);
  // phi_q(tau) = C(N, q) tau^q sum_k C(N - q, k) (-tau)^k, so tau^p has coefficient
  // C(N, q) C(N - q, p - q) (-1)^(p - q) for p >= q.
  for (int p = 0; p <= degree; ++p) {
    for (int q = 0; q <= p; ++q) {
      const double sign = ((p - q) % 2 == 0) ? 1.0 : -1.0;
      m(p, q) = sign * Binomial(degree, q) * Binomial(degree - q, p - q);
    }
  }
  return m;
}

Eigen::MatrixXd MonomialDerivative(int degree) {
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(degree + 1, degree + 1);
  for (int p = 0; p < degree; ++p) d(p, p + 1) = p + 1;
  return d;
}

Eigen::MatrixXd BernsteinDerivative(int degree) {
  const Eigen::MatrixXd m = MonomialToBernstein(degree);
  // M is unit-diagonal up to binomials and lower triangular, so the solve is exact for moderate
  // degrees; rounding removes the last ulp of drift (the result is an integer matrix).
  Eigen::MatrixXd d_b = m.triangularView<Eigen::Lower>().solve(MonomialDerivative(degree) * m);
  return d_b.array().round().matrix();
}

Eigen::MatrixXd DegreeElevation(int degree) {
  const int n = degree;
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n + 2, n + 1);
  // Control point i of the elevated curve: (i / (n + 1)) w_(i-1) + (1 - i / (n + 1)) w_i.
  for (int i = 0; i <= n + 1; ++i) {
    const double a = static_cast<double>(i) / (n + 1);
    if (i >= 1) e(i, i - 1) = a;
    if (i <= n) e(i, i) = 1.0 - a;
  }
  return e;
}

}  // namespace trajbench::poly
