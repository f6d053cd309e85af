// The centre line the protocol keeps of a crosswalk polygon (thesis 4.3; as in the public code of
// the thesis, which then adds it in both directions, see protocol_map.h).
// - A2: the polygon is [edge1[0], edge1[1], edge2[1], edge2[0]] (raw_scene.h); the centre line
//   joins the midpoints (edge1[0] + edge2[0]) / 2 and (edge1[1] + edge2[1]) / 2.
// - WO, four vertices p0..p3: the two long edges are the opposite pair (p0p1, p2p3) or (p1p2,
//   p3p0) with the larger summed length (the first pair on a tie); the centre line joins the
//   midpoints of the two other edges, running along the long ones: (p0 + p3) / 2 -> (p1 + p2) / 2,
//   or (p0 + p1) / 2 -> (p3 + p2) / 2.
// - WO, any other number of vertices (>= 3): the segment through the vertex mean along the
//   principal axis of the vertices, spanning their projections onto it, from the end on the side
//   of the first vertex.
// nullopt for fewer than three vertices (A2: other than four) or an outline of zero extent.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_CROSSWALK_CENTRE_LINE_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_CROSSWALK_CENTRE_LINE_H_

#include <optional>

#include "datasets/scene/dataset_id.h"
#include "datasets/scene/polyline.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::homogenize {

// A two-point polyline (see above).
std::optional<scene::Polyline> CrosswalkCentreLine(const scene::RawPolygon& crosswalk,
                                                   scene::DatasetId dataset);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_CROSSWALK_CENTRE_LINE_H_
