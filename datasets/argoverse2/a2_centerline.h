// The av2 rule for a lane centerline computed from its two boundaries (used for A2 maps that store
// none): when one boundary has a single point, that point is averaged with every point of the
// other; otherwise both boundaries are resampled to kA2CenterlinePoints points equally spaced in
// (3-D) arc length and averaged pointwise.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_CENTERLINE_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_CENTERLINE_H_

#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::argoverse2 {

inline constexpr int kA2CenterlinePoints = 10;

// `num_points` points at arc lengths 0, L / (num_points - 1), ..., L of `points` (L = total 3-D
// length), linearly interpolated; a polyline of length 0 gives num_points copies of its first
// point. Fails on an empty polyline or num_points < 2.
absl::StatusOr<scene::MapPoints> ResampleByArcLength(const scene::MapPoints& points,
                                                     int num_points);

// The centerline of a lane with the given boundaries (rule above). Fails when a boundary is empty.
absl::StatusOr<scene::MapPoints> A2CenterlineFromBoundaries(const scene::MapPoints& left,
                                                            const scene::MapPoints& right);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_CENTERLINE_H_
