// Road edges of an A2 map (A2 stores none): the boundary of the union of its drivable-area
// polygons, for map-based metrics.
//
// Each area is a simple polygon (either orientation, first vertex not repeated, z ignored); areas
// may overlap, share edges or touch. The union's boundary is returned as closed loops (last point
// == first point) with the road on the left: exteriors counter-clockwise, holes clockwise.
// Polygons with fewer than three distinct vertices, zero area, or a coordinate that is not finite
// or beyond 1e9 m are ignored. Points closer than kRoadEdgeTolerance are treated as one point.
// Collinear vertices of the input (and split points) stay in the loops.
//
// Method: every edge is split at its intersections with all other edges (and at other edges'
// vertices lying on it); a piece is kept when its midpoint is not strictly inside another polygon;
// pieces that appear in both directions (a boundary shared by polygons on its two sides) are
// dropped and pieces that appear more than once in one direction are kept once; the pieces are
// chained into loops, taking the leftmost turn where several continue from one vertex (so loops
// touching at a point come out as separate loops). A chain that does not come back to its start
// (possible only through rounding) is closed by joining its ends.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_ROAD_EDGES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_ROAD_EDGES_H_

#include <vector>

#include "datasets/scene/polyline.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::argoverse2 {

inline constexpr double kRoadEdgeTolerance = 1e-6;  // metres

std::vector<scene::Polyline> RoadEdgesFromDrivableAreas(
    const std::vector<scene::RawPolygon>& areas);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_ROAD_EDGES_H_
