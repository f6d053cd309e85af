// Bernstein polynomial basis on tau in [0, 1] and the linear operators around it (thesis 3.2).
//
// Conventions used throughout datasets/poly:
// - phi(tau) is the column vector [phi_0(tau); ...; phi_N(tau)] with
//   phi_n(tau) = C(N, n) (1 - tau)^(N - n) tau^n.
// - A curve of degree N has N + 1 control points stored as the rows of an (N + 1) x d matrix W, so
//   that c(tau) = W^T phi(tau).
// - M is the monomial -> Bernstein change of basis: phi^T(tau) = [1, tau, ..., tau^N] M.
// - D_B = M^-1 D_M M is the derivative with respect to tau expressed in the same degree-N basis:
//   phi'^T(tau) = phi^T(tau) D_B, so the control points of c'(tau) are D_B W.
// All functions accept degrees 0..kMaxBernsteinDegree; callers validate user-supplied degrees.
#ifndef TRAJBENCH_DATASETS_POLY_BERNSTEIN_H_
#define TRAJBENCH_DATASETS_POLY_BERNSTEIN_H_

#include <Eigen/Core>

namespace trajbench::poly {

// Largest supported degree; binomials up to C(30, 15) are exact in double.
inline constexpr int kMaxBernsteinDegree = 30;

// Binomial coefficient C(n, k); 0 when k < 0 or k > n.
double Binomial(int n, int k);

// phi(tau), a vector of degree + 1 values. tau outside [0, 1] extrapolates the polynomial.
Eigen::VectorXd BernsteinBasis(int degree, double tau);

// The order-th derivative of phi with respect to tau: (phi^T D_B^order)^T. order = 0 gives phi.
Eigen::VectorXd BernsteinBasisDerivative(int degree, double tau, int order);

// The matrix whose row i is phi^T(taus[i]) (the thesis' Phi_B^T): taus.size() x (degree + 1).
Eigen::MatrixXd BernsteinBasisMatrix(int degree, const Eigen::Ref<const Eigen::VectorXd>& taus);

// As BernsteinBasisMatrix, but row i is the order-th tau-derivative of phi at taus[i].
Eigen::MatrixXd BernsteinBasisDerivativeMatrix(int degree,
                                               const Eigen::Ref<const Eigen::VectorXd>& taus,
                                               int order);

// M: (degree + 1) x (degree + 1), lower triangular, entry (p, q) (0-based) is the coefficient of
// tau^p in phi_q.
Eigen::MatrixXd MonomialToBernstein(int degree);

// D_M: the derivative operator on monomial coefficients, (D_M)_(p, p+1) = p + 1.
Eigen::MatrixXd MonomialDerivative(int degree);

// D_B = M^-1 D_M M, computed exactly (its entries are integers).
Eigen::MatrixXd BernsteinDerivative(int degree);

// E: (degree + 2) x (degree + 1) such that a degree-N curve with control points W equals the
// degree-(N + 1) curve with control points E W.
Eigen::MatrixXd DegreeElevation(int degree);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_BERNSTEIN_H_
