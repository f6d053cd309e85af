// Piecewise total-least-squares fit of a long map element (thesis 4.4: WO lanes are split in half
// recursively and each half fitted again until the average fit error of every piece is below
// 0.1 m).
//
// A piece [first, last] of the polyline is fitted with FitTotalLeastSquares. It is split into
// [first, mid] and [mid, last], mid = first + (last - first) / 2 (the halves share the middle
// point), while all of these hold:
//   - its average fit error is >= max_average_fit_error (the thesis' criterion; the public code
//     of the thesis tests the end-point error instead),
//   - it has at least min_points_to_split points (the public code's ">= 8 points"), and
//   - it lies fewer than max_depth halvings below the whole polyline (the public code's "<= 3
//     levels", so at most 2^max_depth pieces).
// A piece that cannot be split is kept even if its error is above the threshold.
#ifndef TRAJBENCH_DATASETS_POLY_LANE_FIT_H_
#define TRAJBENCH_DATASETS_POLY_LANE_FIT_H_

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/poly/tls_fit.h"

namespace trajbench::poly {

struct LaneFitOptions {
  TlsFitOptions tls;                   // how each piece is fitted
  double max_average_fit_error = 0.1;  // split while a piece's AFE is >= this [m], > 0
  int min_points_to_split = 8;         // >= 3, so that both halves have >= 2 points
  int max_depth = 3;                   // >= 0
};

struct LanePiece {
  int first_point = 0;        // index of the piece's first point in the input
  int last_point = 0;         // index of its last point (the next piece's first point)
  double start_length = 0.0;  // chord length of the input up to first_point [m]
  TlsFitResult fit;           // curve over [0, chord length of the piece]
};

// The pieces in polyline order: pieces.front().first_point == 0, pieces.back().last_point ==
// points.rows() - 1, and each last_point equals the next first_point. Errors: those of
// FitTotalLeastSquares for the whole polyline or a piece (e.g. a half whose points all coincide;
// the message names the piece), and options out of range.
absl::StatusOr<std::vector<LanePiece>> FitLanePiecewise(
    const Eigen::Ref<const MapElementPoints>& points, const LaneFitOptions& options = {});

}  // namespace trajbench::poly

#endif  // TRAJBENCH_DATASETS_POLY_LANE_FIT_H_
