// Total-least-squares fit of one Bernstein curve to the ordered sample points of a map element
// (thesis 4.4, "Map as Polynomial"; Borges & Pastva 2002).
//
// Unlike a trajectory, a polyline carries no parameter per point. The fit starts from chord-length
// parameters tau_l = (accumulated distance to p_l) / (total distance) and minimises the variable-
// projection residual
//   eps(tau) = || P_perp(tau) p_x ||^2 + || P_perp(tau) p_y ||^2,  P_perp = I - Phi^T (Phi^T)^+,
// over tau by Gauss-Newton, tau <- tau - alpha J^+ eps, with J = d eps / d tau the Golub-Pereyra
// derivative of the projected residual vector and the pivoted QR Phi^T Pi = [Q1 Q2] [R11; 0]:
//   J_c = -(Q2 Q2^T diag(P p_c) + P^T diag(Q2 Q2^T p_c)),  P = dPhi^T Pi R11^-1 Q1^T,  c = x, y.
// The thesis prints J without the leading minus; with it J is the true derivative of the residual
// vector and the update above descends. Then the control points are the least-squares solution at
// the final tau. J^+ eps is computed exactly but without forming J (2L x L): the cost of an
// iteration grows as L (N + 1)^2, not L^3 (tls_fit.cc explains the algebra).
//
// Choices the thesis leaves open (all options below default to the thesis values):
// - Stopping: at most max_iterations updates, or as soon as eps(tau) < residual_tolerance (or
//   eps = 0). The thesis states "1e-5 metres" for eps(tau), which is a sum of squared distances;
//   the number is applied to eps(tau) itself [m^2].
// - Step size: alpha = 1, 1/2, 1/4, ... (at most max_step_halvings halvings) until eps decreases;
//   if no trial decreases eps the iteration stops at the current tau.
// - tau in [0, 1]: eps(tau) is unchanged by any affine map of tau (polynomials of degree N in
//   a tau + b are polynomials of degree N in tau), which is why J has {1, tau} in its null space
//   and J^+ leaves the end parameters free. After each step tau is mapped affinely so that
//   tau_1 = 0 and tau_L = 1 (this does not change eps), then interior values are clamped to
//   [0, 1] (this may; the decrease test uses the clamped tau). A step that reverses the end
//   parameters is rejected like a step that does not decrease eps.
// - If the Gauss-Newton system is degenerate (the fitted curve has zero speed at a sample, or J is
//   singular beyond the affine directions) the iteration stops at the current tau.
// - Parameter interval: the curve spans s in [0, total chord length] metres with s = tau * length,
//   so derivatives of the curve are per metre (unit speed along a straight line).
// - Fewer distinct parameters than N + 1 (L <= N, or repeated points; numerically: a pivot of the
//   QR below 1e-10 of the first): no iteration, and the exact interpolant of the highest degree the
//   data determine (a line through two points, a parabola through three, ...) is degree-elevated
//   to N. This keeps the fit independent of the coordinate frame, which a minimum-norm
//   control-point solution would not be.
// Points are centred on their mean internally, so large map coordinates do not cost precision.
#ifndef TRAJBENCH_DATASETS_POLY_TLS_FIT_H_
#define TRAJBENCH_DATASETS_POLY_TLS_FIT_H_

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "datasets/poly/bernstein_curve.h"

namespace trajbench::poly {

// The ordered sample points of a map element, one (x, y) row per point, in metres.
using MapElementPoints = Eigen::Matrix<double, Eigen::Dynamic, 2>;

struct TlsFitOptions {
  int degree = 3;                    // 1..kMaxBernsteinDegree
  int max_iterations = 3;            // Gauss-Newton updates, >= 0
  double residual_tolerance = 1e-5;  // stop once eps(tau) is below this [m^2], >= 0
  int max_step_halvings = 8;         // trials alpha = 1 .. 2^-max_step_halvings, 0..52
};

struct TlsFitResult {
  BernsteinCurve curve;            // degree N over [0, total chord length] metres
  Eigen::VectorXd taus;            // final tau of every point, tau_1 = 0, tau_L = 1, all in [0, 1]
  double residual = 0.0;           // sum over points of |p_l - c(tau_l)|^2, i.e. eps(tau) [m^2]
  double average_fit_error = 0.0;  // mean over points of |p_l - c(tau_l)| [m]
  int iterations = 0;              // accepted Gauss-Newton updates
};

// The Borges-Pastva total-least-squares fit described above. Errors (InvalidArgumentError): fewer
// than 2 points, a non-finite coordinate (the message names the point), all points coinciding
// (zero length), options out of range.
absl::StatusOr<TlsFitResult> FitTotalLeastSquares(const Eigen::Ref<const MapElementPoints>& points,
                                                  const TlsFitOptions& options = {});

// Plain least squares at the chord-length parameters (the starting point of the TLS fit, no
// Gauss-Newton update), for comparison. Same conventions and errors.
absl::StatusOr<TlsFitResult> FitChordLengthLeastSquares(
    const Eigen::Ref<const MapElementPoints>& points, int degree = 3);

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_TLS_FIT_H_
