// The polynomial form of a protocol map element (thesis 4.4): poly::FitLanePiecewise (TLS,
// degree 3, split in halves while a piece's average fit error is >= 0.1 m) over the polyline's
// points, each piece expressed over the polyline's arc length: [start_length, start_length +
// piece length] metres (scene.h). Repeated consecutive points are left out of the fit (they add
// no arc length, and a piece of coinciding points cannot be fitted).
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_MAP_PIECES_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_MAP_PIECES_H_

#include <vector>

#include "absl/status/statusor.h"
#include "datasets/scene/polyline.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

// The pieces in polyline order. Errors are those of poly::FitLanePiecewise (fewer than two
// distinct points).
absl::StatusOr<std::vector<scene::BernsteinPiece>> FitMapPieces(const scene::Polyline& polyline);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_MAP_PIECES_H_
