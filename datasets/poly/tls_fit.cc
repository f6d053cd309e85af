#include "datasets/poly/tls_fit.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "datasets/poly/bernstein.h"

namespace trajbench::poly {
namespace {

// Largest useful number of step halvings: below 2^-52 a step no longer changes a tau in [0, 1].
constexpr int kMaxStepHalvings = 52;

// Relative size of a QR pivot below which Phi^T counts as rank deficient: the parameters then
// determine fewer than N + 1 basis functions (a condition number above 1e10).
constexpr double kRankTolerance = 1e-10;

// A sample where the fitted curve is slower than this fraction of its fastest sample counts as a
// stationary point, where the tangential Gauss-Newton correction is undefined.
constexpr double kMinRelativeSpeed = 1e-9;

// Columns of the two blocks of the Gauss-Newton system below, 2 (N + 1) each.
constexpr int BlockColumns(int basis_columns) {
  return basis_columns == Eigen::Dynamic ? Eigen::Dynamic : 2 * basis_columns;
}
constexpr int FactorColumns(int basis_columns) {
  return basis_columns == Eigen::Dynamic ? Eigen::Dynamic : 4 * basis_columns;
}

// Small dense kernels for the fixed-size systems of one Gauss-Newton step. Eigen's general
// triangular solvers are built for large blocks and dominate the run time at these sizes.

// In place: the strict lower triangle of a becomes that of its Cholesky factor L (a = L L^T) and
// the diagonal holds 1 / L(j, j); the strict upper triangle is not read. False unless a is
// numerically positive definite.
template <typename Matrix>
bool CholeskyInPlace(Matrix& a) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double diagonal = a(j, j);
    for (Eigen::Index k = 0; k < j; ++k) diagonal -= a(j, k) * a(j, k);
    if (!(diagonal > 0.0)) return false;
    const double inverse = 1.0 / std::sqrt(diagonal);
    a(j, j) = inverse;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double value = a(i, j);
      for (Eigen::Index k = 0; k < j; ++k) value -= a(i, k) * a(j, k);
      a(i, j) = value * inverse;
    }
  }
  return true;
}

// In place: b <- L^-1 b for a factor from CholeskyInPlace.
template <typename Factor, typename Matrix>
void ForwardSubstitute(const Factor& l, Matrix& b) {
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    for (Eigen::Index i = 0; i < l.rows(); ++i) {
      double value = b(i, c);
      for (Eigen::Index k = 0; k < i; ++k) value -= l(i, k) * b(k, c);
      b(i, c) = value * l(i, i);
    }
  }
}

// In place: b <- L^-T b for a factor from CholeskyInPlace.
template <typename Factor, typename Matrix>
void BackSubstitute(const Factor& l, Matrix& b) {
  for (Eigen::Index c = 0; c < b.cols(); ++c) {
    for (Eigen::Index i = l.rows() - 1; i >= 0; --i) {
      double value = b(i, c);
      for (Eigen::Index k = i + 1; k < l.rows(); ++k) value -= l(k, i) * b(k, c);
      b(i, c) = value * l(i, i);
    }
  }
}

// The inverse of the upper triangle of r (square, non-singular diagonal).
template <typename Square, typename Matrix>
Square UpperTriangularInverse(const Matrix& r) {
  const Eigen::Index n = r.rows();
  Square inverse = Square::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    inverse(j, j) = 1.0 / r(j, j);
    for (Eigen::Index i = j - 1; i >= 0; --i) {
      double value = 0.0;
      for (Eigen::Index k = i + 1; k <= j; ++k) value += r(i, k) * inverse(k, j);
      inverse(i, j) = -value / r(i, i);
    }
  }
  return inverse;
}

// The Borges-Pastva iteration for N + 1 = kColumns basis functions (Eigen::Dynamic: any degree).
// All work arrays are sized once per fit; the Gauss-Newton loop does not allocate for fixed
// kColumns.
//
// The Gauss-Newton direction delta = J^+ eps is computed without forming J (2L x L). With
// G_c = diag(g_c), g_c = dPhi^T w_c the curve's tau-derivative at the samples, r_c = Q2 Q2^T p_c
// the residual, R_c = diag(r_c), Q1 = Phi^T Pi R11^-1 and B = dPhi^T Pi R11^-1 (so P = B Q1^T):
//   J_c = -(G_c - Q1 Q1^T G_c + Q1 B^T R_c),
// and because r_c is orthogonal to range(Q1) the normal equations J^T J delta = J^T eps read
//   (D^2 - sum_c G_c Q1 Q1^T G_c + sum_c R_c B B^T R_c) delta = -sum_c G_c r_c,  D^2 = sum_c G_c^2.
// J^T J is singular exactly on {1, tau} (see the header), and J^+ eps is the least-squares
// solution orthogonal to {1, tau}. Every least-squares solution can be shifted along {1, tau} to
// vanish at both ends, so one is found with delta_1 = delta_L = 0 (where J^T J is regular) and then
// projected: J^+ eps = delta - N (N^T N)^-1 N^T delta, N = [1, tau].
// In z = D delta, with the unit tangents u_c = g_c / |g| and rows 1 and L of M^T, Y and b zeroed
// (which pins z_1 = z_L = 0), the regular system is
//   (I + Y Y^T - M^T M) z = b,  b = -sum_c u_c .* r_c,
//   M^T = [diag(u_x) Q1, diag(u_y) Q1],  Y = [D^-1 R_x B, D^-1 R_y B]  (L x 2 (N + 1) each).
// A = I + Y Y^T and the Schur complement T = I - M A^-1 M^T are both symmetric positive definite
// (the whole matrix is), so two small Cholesky factorisations C = I + Y^T Y = Lc Lc^T and
// T = I - M M^T + V^T V = Lt Lt^T, V = Lc^-1 Y^T M^T, solve it (Woodbury twice):
//   t = T^-1 (M b - V^T Lc^-1 Y^T b),  z = b + M^T t - Y Lc^-T (Lc^-1 Y^T b + V t).
// Every product with Y or M^T needs only the Gram matrix of [M^T, Y]. All L-row matrices are the
// basis times a small matrix: Q1 = Phi^T E and B = Phi^T D_B E with E = Pi R11^-1.
template <int kColumns>
class BorgesPastvaSolver {
 public:
  using Basis = Eigen::Matrix<double, Eigen::Dynamic, kColumns>;
  using Square = Eigen::Matrix<double, kColumns, kColumns>;
  using Control = Eigen::Matrix<double, kColumns, 2>;
  static constexpr int kBlock = BlockColumns(kColumns);
  static constexpr int kFactor = FactorColumns(kColumns);
  using Factor = Eigen::Matrix<double, Eigen::Dynamic, kFactor>;
  using Gram = Eigen::Matrix<double, kFactor, kFactor>;
  using FactorVector = Eigen::Matrix<double, kFactor, 1>;
  using BlockMatrix = Eigen::Matrix<double, kBlock, kBlock>;
  using BlockVector = Eigen::Matrix<double, kBlock, 1>;

  // The binomials C(N, n) and D_B of the degree; computed once per process for a fixed degree.
  struct Constants {
    static Constants Compute(int degree) {
      Constants constants{BernsteinDerivative(degree), {}};
      for (int n = 0; n <= degree; ++n) constants.binomials[n] = Binomial(degree, n);
      return constants;
    }
    static Constants For(int degree) {
      if constexpr (kColumns == Eigen::Dynamic) {
        return Compute(degree);
      } else {
        static const Constants fixed = Compute(kColumns - 1);
        return fixed;
      }
    }
    Square derivative;
    std::array<double, kMaxBernsteinDegree + 1> binomials;
  };

  // Phi^T at one tau vector, its QR with column pivoting Phi^T Pi = Q R and the residual there.
  struct Factorization {
    Factorization(Eigen::Index rows, int columns)
        : basis(rows, columns), triangle(rows, columns), rotated(rows, 2) {}
    Basis basis;
    Basis triangle;  // R in the leading rank x rank block, the rest is scratch
    // Column k of Phi^T Pi is column permutation[k] of Phi^T.
    std::array<int, kMaxBernsteinDegree + 1> permutation{};
    MapElementPoints rotated;  // Q^T p
    int rank = 0;              // numerical rank of Phi^T
    double residual = 0.0;     // eps(tau) = |Q2^T p_x|^2 + |Q2^T p_y|^2
    bool full_rank = false;
  };

  // centred: the points minus their mean.
  BorgesPastvaSolver(const MapElementPoints& centred, int degree)
      : points_(centred),
        dynamic_degree_(degree),
        constants_(Constants::For(degree)),
        first_(centred.rows(), columns()),
        second_(centred.rows(), columns()) {
    const Eigen::Index rows = points_.rows();
    q1_.resize(rows, columns());
    b_.resize(rows, columns());
    residual_.resize(rows, 2);
    tangent_.resize(rows, 2);
    inverse_speed_.resize(rows);
    factor_.resize(rows, 4 * columns());
    combination_.resize(4 * columns());
    gram_.resize(4 * columns(), 4 * columns());
    rhs_.resize(rows);
    taus_.resize(rows);
    trial_taus_.resize(rows);
    delta_.resize(rows);
  }
  BorgesPastvaSolver(const BorgesPastvaSolver&) = delete;
  BorgesPastvaSolver& operator=(const BorgesPastvaSolver&) = delete;

  // Compile-time constants for a fixed kColumns, so that the basis loops unroll.
  int degree() const { return kColumns == Eigen::Dynamic ? dynamic_degree_ : kColumns - 1; }
  int columns() const { return degree() + 1; }

  // Runs at most max_iterations Gauss-Newton updates from the given taus. Afterwards taus() and
  // current() describe the final parameters.
  int Iterate(const Eigen::VectorXd& initial_taus, const TlsFitOptions& options) {
    taus_ = initial_taus;
    Factorize(taus_, current_);
    int iterations = 0;
    // An exact fit (eps = 0) cannot improve, even with a zero tolerance.
    while (iterations < options.max_iterations && current().full_rank &&
           current().residual >= options.residual_tolerance && current().residual > 0.0) {
      if (!GaussNewtonDirection()) break;
      if (!LineSearch(options.max_step_halvings)) break;
      std::swap(current_, trial_);
      taus_.swap(trial_taus_);
      ++iterations;
    }
    return iterations;
  }

  const Eigen::VectorXd& taus() const { return taus_; }
  const Factorization& current() const { return *current_; }

  // Least-squares control points (centred frame) at taus(); for rank-deficient Phi^T the exact
  // interpolant of the highest determined degree, elevated to degree N.
  ControlPoints ControlPointsAtTaus() const {
    const Factorization& f = current();
    const int rank = f.rank;
    if (rank == columns()) return InverseFactor(f) * f.rotated.topRows(columns());
    const Eigen::MatrixXd low_basis = BernsteinBasisMatrix(rank - 1, taus_);
    ControlPoints control = low_basis.colPivHouseholderQr().solve(points_);
    for (int low = rank - 1; low < degree(); ++low) control = DegreeElevation(low) * control;
    return control;
  }

 private:
  void Factorize(const Eigen::VectorXd& taus, Factorization* f) const {
    std::array<double, kMaxBernsteinDegree + 1> tau_pow;
    std::array<double, kMaxBernsteinDegree + 1> rest_pow;
    for (Eigen::Index l = 0; l < taus.size(); ++l) {
      const double tau = taus(l);
      tau_pow[0] = 1.0;
      rest_pow[0] = 1.0;
      for (int i = 1; i <= degree(); ++i) {
        tau_pow[i] = tau_pow[i - 1] * tau;
        rest_pow[i] = rest_pow[i - 1] * (1.0 - tau);
      }
      for (int n = 0; n <= degree(); ++n) {
        f->basis(l, n) = constants_.binomials[n] * rest_pow[degree() - n] * tau_pow[n];
      }
    }
    PivotedHouseholderQr(f);
  }

  // Householder QR with column pivoting (Businger-Golub) of f->basis, applying Q^T to the points
  // on the way; Q itself is not kept. Stops when the largest remaining column norm falls to
  // kRankTolerance of the first pivot's.
  void PivotedHouseholderQr(Factorization* f) const {
    Basis& a = f->triangle;
    MapElementPoints& y = f->rotated;
    a = f->basis;
    y = points_;
    const Eigen::Index rows = a.rows();
    const int steps = static_cast<int>(std::min<Eigen::Index>(rows, columns()));
    for (int j = 0; j < columns(); ++j) f->permutation[j] = j;
    f->rank = 0;
    double first_norm = 0.0;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Index length = rows - k;
      int pivot = k;
      double pivot_norm2 = -1.0;
      for (int j = k; j < columns(); ++j) {
        const double norm2 = a.col(j).tail(length).squaredNorm();
        if (norm2 > pivot_norm2) {
          pivot_norm2 = norm2;
          pivot = j;
        }
      }
      if (pivot != k) {
        a.col(k).swap(a.col(pivot));
        std::swap(f->permutation[k], f->permutation[pivot]);
      }
      const double norm = std::sqrt(pivot_norm2);
      if (k == 0) first_norm = norm;
      if (!(norm > kRankTolerance * first_norm)) break;
      // H = I - v v^T / (-alpha v_0) maps the column onto alpha e_1.
      auto v = a.col(k).tail(length);
      const double alpha = v(0) > 0.0 ? -norm : norm;
      v(0) -= alpha;
      const double scale = 1.0 / (-alpha * v(0));
      for (int j = k + 1; j < columns(); ++j) {
        auto column = a.col(j).tail(length);
        column -= (scale * v.dot(column)) * v;
      }
      for (int c = 0; c < 2; ++c) {
        auto column = y.col(c).tail(length);
        column -= (scale * v.dot(column)) * v;
      }
      v.setZero();
      v(0) = alpha;
      ++f->rank;
    }
    f->full_rank = f->rank == columns();
    f->residual = y.bottomRows(rows - f->rank).squaredNorm();
  }

  // E = Pi R11^-1 of a full-rank factorization, so that Q1 = Phi^T E and w = E Q1^T p.
  Square InverseFactor(const Factorization& f) const {
    const Square inverse =
        UpperTriangularInverse<Square>(f.triangle.topLeftCorner(columns(), columns()));
    Square permuted(columns(), columns());
    for (int k = 0; k < columns(); ++k) permuted.row(f.permutation[k]) = inverse.row(k);
    return permuted;
  }

  // delta_ = J^+ eps at the current factorization; false if the system is degenerate.
  bool GaussNewtonDirection() {
    const Factorization& f = current();
    const int m = columns();
    const int block = 2 * m;
    const Eigen::Index last = taus_.size() - 1;

    const Square inverse_factor = InverseFactor(f);
    const Control control = inverse_factor * f.rotated.topRows(m);  // w = E Q1^T p
    const Control derivative_control = constants_.derivative * control;
    const Square derivative_factor = constants_.derivative * inverse_factor;
    q1_.noalias() = f.basis.lazyProduct(inverse_factor);
    b_.noalias() = f.basis.lazyProduct(derivative_factor);
    residual_.noalias() = points_ - f.basis.lazyProduct(control);
    tangent_.noalias() = f.basis.lazyProduct(derivative_control);  // g = dPhi^T w
    inverse_speed_ = tangent_.rowwise().norm();
    if (!(inverse_speed_.minCoeff() > kMinRelativeSpeed * inverse_speed_.maxCoeff())) return false;
    inverse_speed_ = inverse_speed_.cwiseInverse();
    tangent_.array().colwise() *= inverse_speed_.array();  // u
    rhs_ = -(tangent_.col(0).cwiseProduct(residual_.col(0)) +
             tangent_.col(1).cwiseProduct(residual_.col(1)));  // b
    residual_.array().colwise() *= inverse_speed_.array();     // D^-1 r

    factor_.leftCols(m) = q1_.array().colwise() * tangent_.col(0).array();
    factor_.middleCols(m, m) = q1_.array().colwise() * tangent_.col(1).array();
    factor_.middleCols(2 * m, m) = b_.array().colwise() * residual_.col(0).array();
    factor_.middleCols(3 * m, m) = b_.array().colwise() * residual_.col(1).array();
    factor_.row(0).setZero();
    factor_.row(last).setZero();
    rhs_(0) = 0.0;
    rhs_(last) = 0.0;

    // The lower triangle of the Gram matrix (all that is read below).
    for (Eigen::Index j = 0; j < factor_.cols(); ++j) {
      for (Eigen::Index i = j; i < factor_.cols(); ++i) {
        gram_(i, j) = factor_.col(i).dot(factor_.col(j));
      }
    }
    projected_.noalias() = factor_.transpose() * rhs_;  // [M b; Y^T b]
    correction_factor_ = gram_.bottomRightCorner(block, block);
    correction_factor_.diagonal().array() += 1.0;
    if (!CholeskyInPlace(correction_factor_)) return false;
    cross_ = gram_.bottomLeftCorner(block, block);
    ForwardSubstitute(correction_factor_, cross_);  // V
    schur_factor_ = -gram_.topLeftCorner(block, block);
    schur_factor_.noalias() += cross_.transpose().lazyProduct(cross_);
    schur_factor_.diagonal().array() += 1.0;
    if (!CholeskyInPlace(schur_factor_)) return false;
    correction_rhs_ = projected_.tail(block);
    ForwardSubstitute(correction_factor_, correction_rhs_);  // Lc^-1 Y^T b
    tangential_rhs_ = projected_.head(block);
    tangential_rhs_.noalias() -= cross_.transpose() * correction_rhs_;
    ForwardSubstitute(schur_factor_, tangential_rhs_);
    BackSubstitute(schur_factor_, tangential_rhs_);  // t
    correction_rhs_.noalias() += cross_ * tangential_rhs_;
    BackSubstitute(correction_factor_, correction_rhs_);
    combination_.head(block) = tangential_rhs_;
    combination_.tail(block) = -correction_rhs_;
    rhs_.noalias() += factor_ * combination_;
    delta_ = rhs_.cwiseProduct(inverse_speed_);

    // Remove the {1, tau} component: the minimum-norm solution J^+ eps.
    Eigen::Matrix2d normal;
    normal << static_cast<double>(taus_.size()), taus_.sum(), taus_.sum(), taus_.squaredNorm();
    const Eigen::Vector2d moments(delta_.sum(), taus_.dot(delta_));
    const Eigen::Vector2d coefficients = normal.inverse() * moments;
    delta_.array() -= coefficients(0) + coefficients(1) * taus_.array();
    return delta_.allFinite();
  }

  // Tries tau - alpha delta for alpha = 1, 1/2, ...; on success *trial_ and trial_taus_ hold the
  // accepted step.
  bool LineSearch(int max_step_halvings) {
    const Eigen::Index last = taus_.size() - 1;
    const double current_residual = current().residual;
    for (int halving = 0; halving <= max_step_halvings; ++halving) {
      const double alpha = std::ldexp(1.0, -halving);
      trial_taus_ = taus_ - alpha * delta_;
      const double start = trial_taus_(0);
      const double span = trial_taus_(last) - start;
      if (!(span > 0.0) || !std::isfinite(span)) continue;
      trial_taus_ = ((trial_taus_.array() - start) / span).cwiseMax(0.0).cwiseMin(1.0);
      trial_taus_(0) = 0.0;
      trial_taus_(last) = 1.0;
      Factorize(trial_taus_, trial_);
      if (trial_->full_rank && trial_->residual < current_residual) return true;
    }
    return false;
  }

  const MapElementPoints& points_;
  const int dynamic_degree_;
  const Constants constants_;
  Factorization first_;
  Factorization second_;
  Factorization* current_ = &first_;
  Factorization* trial_ = &second_;
  Basis q1_;
  Basis b_;
  MapElementPoints residual_;
  MapElementPoints tangent_;
  Eigen::VectorXd inverse_speed_;  // 1 / |g|
  Factor factor_;                  // [M^T, Y]
  Gram gram_;
  FactorVector projected_;
  FactorVector combination_;
  BlockMatrix correction_factor_;  // Lc
  BlockMatrix cross_;              // V
  BlockMatrix schur_factor_;       // Lt
  BlockVector correction_rhs_;
  BlockVector tangential_rhs_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd taus_;
  Eigen::VectorXd trial_taus_;
  Eigen::VectorXd delta_;
};

absl::Status ValidatePoints(const Eigen::Ref<const MapElementPoints>& points, int degree) {
  if (degree < 1 || degree > kMaxBernsteinDegree) {
    return absl::InvalidArgumentError(
        absl::StrCat("TLS fit: degree ", degree, " is outside 1..", kMaxBernsteinDegree));
  }
  if (points.rows() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat("TLS fit: need at least 2 points, got ", points.rows()));
  }
  for (Eigen::Index l = 0; l < points.rows(); ++l) {
    if (!points.row(l).allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("TLS fit: point ", l,
                                                     " has a non-finite coordinate (", points(l, 0),
                                                     ", ", points(l, 1), ")"));
    }
  }
  return absl::OkStatus();
}

absl::Status ValidateOptions(const TlsFitOptions& options) {
  if (options.max_iterations < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("TLS fit: max_iterations ", options.max_iterations, " is negative"));
  }
  if (!(options.residual_tolerance >= 0.0) || !std::isfinite(options.residual_tolerance)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TLS fit: residual_tolerance ", options.residual_tolerance, " is not a finite value >= 0"));
  }
  if (options.max_step_halvings < 0 || options.max_step_halvings > kMaxStepHalvings) {
    return absl::InvalidArgumentError(absl::StrCat("TLS fit: max_step_halvings ",
                                                   options.max_step_halvings, " is outside 0..",
                                                   kMaxStepHalvings));
  }
  return absl::OkStatus();
}

template <int kColumns>
TlsFitResult Fit(const MapElementPoints& centred, const Eigen::RowVector2d& centre,
                 const Eigen::VectorXd& chord_taus, double length, const TlsFitOptions& options) {
  BorgesPastvaSolver<kColumns> solver(centred, options.degree);
  TlsFitResult result;
  result.iterations = solver.Iterate(chord_taus, options);
  const ControlPoints control = solver.ControlPointsAtTaus();
  const MapElementPoints errors = centred - solver.current().basis.lazyProduct(control);
  result.residual = errors.squaredNorm();
  result.average_fit_error = errors.rowwise().norm().mean();
  result.taus = solver.taus();
  result.curve = BernsteinCurve(control.rowwise() + centre, 0.0, length);
  return result;
}

}  // namespace

absl::StatusOr<TlsFitResult> FitTotalLeastSquares(const Eigen::Ref<const MapElementPoints>& points,
                                                  const TlsFitOptions& options) {
  if (absl::Status status = ValidatePoints(points, options.degree); !status.ok()) return status;
  if (absl::Status status = ValidateOptions(options); !status.ok()) return status;

  const Eigen::Index count = points.rows();
  Eigen::VectorXd chord_taus(count);
  chord_taus(0) = 0.0;
  for (Eigen::Index l = 1; l < count; ++l) {
    chord_taus(l) = chord_taus(l - 1) + (points.row(l) - points.row(l - 1)).norm();
  }
  const double length = chord_taus(count - 1);
  if (!(length > 0.0) || !std::isfinite(length)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "TLS fit: the ", count, " points have chord length ", length,
        "; a map element needs a finite positive length (all points coincide or overflow)"));
  }
  chord_taus /= length;

  const Eigen::RowVector2d centre = points.colwise().mean();
  const MapElementPoints centred = points.rowwise() - centre;
  if (options.degree == 3) return Fit<4>(centred, centre, chord_taus, length, options);
  return Fit<Eigen::Dynamic>(centred, centre, chord_taus, length, options);
}

absl::StatusOr<TlsFitResult> FitChordLengthLeastSquares(
    const Eigen::Ref<const MapElementPoints>& points, int degree) {
  TlsFitOptions options;
  options.degree = degree;
  options.max_iterations = 0;
  return FitTotalLeastSquares(points, options);
}

}  // namespace trajbench::poly
