// A2 map JSON (log_map_archive_<id>.json) <-> scene::RawMap.
//
// Layout: an object with drivable_areas, lane_segments and pedestrian_crossings (all three
// required), each an object keyed by the decimal id. Points are {"x", "y", "z"} numbers. Lane
// segment: id, is_intersection, lane_type (VEHICLE | BIKE | BUS), left/right_lane_boundary (point
// lists), left/right_lane_mark_type (strings), left/right_neighbor_id (integer or null),
// predecessors / successors (integer lists, ids of lanes absent from the map are kept), centerline
// (optional point list). Pedestrian crossing: id, edge1, edge2 (point lists). Drivable area: id,
// area_boundary (point list). Every point list has at least one point.
//
// Parsing: elements keep file order; a key must equal its element's id; a stored centerline is
// kept (kStored), a missing one is derived from the boundaries with the av2 rule (a2_centerline.h,
// kDerivedFromBoundaries); a neighbour id becomes one RawLaneNeighbor with indices -1; a crossing
// polygon is edge1 followed by edge2 reversed ([e1[0], e1[1], e2[1], e2[0]] for 2-point edges).
// Errors name the source and the JSON path, e.g.
// `map.json: lane_segments["123"].left_lane_boundary[4].x: expected a number`.
//
// Encoding writes the same layout in RawMap order: a crossing polygon of n vertices is split into
// edge1 = the first n / 2 vertices and edge2 = the rest reversed (the inverse of parsing); derived
// centerlines are not written (parsing derives them again). Only what A2 can hold is written:
// CheckA2MapEncodable says whether a map survives the round trip.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_MAP_JSON_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_MAP_JSON_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::argoverse2 {

// Parses map JSON text; `source` names it in error messages.
absl::StatusOr<scene::RawMap> ParseA2MapJson(std::string_view json, const std::string& source);

// Reads and parses the file at `path`.
absl::StatusOr<scene::RawMap> ReadA2MapJson(const std::string& path);

// The map as A2 map JSON.
std::string EncodeA2MapJson(const scene::RawMap& map);

// Ok when EncodeA2MapJson(map) parses back to `map`: lane types are vehicle / bike / bus lanes, at
// most one neighbour per side (feature id only, indices -1, no boundaries), no WO-only lane fields,
// no WO-only map features, every point finite, every crossing with at least 2 vertices, every
// boundary non-empty, ids unique within each section. The message names the element and field.
absl::Status CheckA2MapEncodable(const scene::RawMap& map);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_MAP_JSON_H_
