#include "datasets/poly/lane_fit.h"

#include <cmath>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::poly {
namespace {

absl::Status ValidateLaneOptions(const LaneFitOptions& options) {
  if (!(options.max_average_fit_error > 0.0) || !std::isfinite(options.max_average_fit_error)) {
    return absl::InvalidArgumentError(absl::StrCat("lane fit: max_average_fit_error ",
                                                   options.max_average_fit_error,
                                                   " is not a finite value > 0"));
  }
  if (options.min_points_to_split < 3) {
    return absl::InvalidArgumentError(
        absl::StrCat("lane fit: min_points_to_split ", options.min_points_to_split, " is below 3"));
  }
  if (options.max_depth < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("lane fit: max_depth ", options.max_depth, " is negative"));
  }
  return absl::OkStatus();
}

// Fits points [first, last] and appends it, or its halves, to pieces. Errors of the whole
// polyline (depth 0) are passed on unchanged, those of a piece name the piece.
absl::Status FitPiece(const Eigen::Ref<const MapElementPoints>& points,
                      const Eigen::VectorXd& cumulative_length, int first, int last, int depth,
                      const LaneFitOptions& options, std::vector<LanePiece>* pieces) {
  const int count = last - first + 1;
  absl::StatusOr<TlsFitResult> fit =
      FitTotalLeastSquares(points.middleRows(first, count), options.tls);
  if (!fit.ok()) {
    if (depth == 0) return fit.status();
    return absl::InvalidArgumentError(
        absl::StrCat("lane fit: piece [", first, ", ", last, "]: ", fit.status().message()));
  }
  const bool split = fit->average_fit_error >= options.max_average_fit_error &&
                     count >= options.min_points_to_split && depth < options.max_depth;
  if (!split) {
    pieces->push_back(LanePiece{first, last, cumulative_length(first), *std::move(fit)});
    return absl::OkStatus();
  }
  const int mid = first + (last - first) / 2;
  if (absl::Status status =
          FitPiece(points, cumulative_length, first, mid, depth + 1, options, pieces);
      !status.ok()) {
    return status;
  }
  return FitPiece(points, cumulative_length, mid, last, depth + 1, options, pieces);
}

}  // namespace

absl::StatusOr<std::vector<LanePiece>> FitLanePiecewise(
    const Eigen::Ref<const MapElementPoints>& points, const LaneFitOptions& options) {
  if (absl::Status status = ValidateLaneOptions(options); !status.ok()) return status;
  const int count = static_cast<int>(points.rows());
  Eigen::VectorXd cumulative_length = Eigen::VectorXd::Zero(count);
  for (int l = 1; l < count; ++l) {
    cumulative_length(l) = cumulative_length(l - 1) + (points.row(l) - points.row(l - 1)).norm();
  }
  std::vector<LanePiece> pieces;
  if (absl::Status status = FitPiece(points, cumulative_length, 0, count - 1, 0, options, &pieces);
      !status.ok()) {
    return status;
  }
  return pieces;
}

}  // namespace trajbench::poly
