#include "datasets/homogenize/map_pieces.h"

#include "datasets/poly/lane_fit.h"

namespace trajbench::homogenize {

absl::StatusOr<std::vector<scene::BernsteinPiece>> FitMapPieces(const scene::Polyline& polyline) {
  const std::vector<Eigen::Vector2d>& all = polyline.points();
  poly::MapElementPoints points(polyline.size(), 2);
  int rows = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    if (rows > 0 && all[i] == all[i - 1]) continue;
    points.row(rows++) = all[i].transpose();
  }
  points.conservativeResize(rows, 2);
  absl::StatusOr<std::vector<poly::LanePiece>> fitted = poly::FitLanePiecewise(points);
  if (!fitted.ok()) return fitted.status();
  std::vector<scene::BernsteinPiece> pieces;
  pieces.reserve(fitted->size());
  for (const poly::LanePiece& piece : *fitted) {
    const poly::BernsteinCurve& curve = piece.fit.curve;
    pieces.push_back(
        {curve.control_points(), piece.start_length + curve.s0(), piece.start_length + curve.s1()});
  }
  return pieces;
}

}  // namespace trajbench::homogenize
