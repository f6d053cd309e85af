// The map a model may see under the protocol (thesis 4.3): lane centerlines and crosswalk centre
// lines, nothing else.
// - Lanes of type kVehicleLane / kBikeLane / kBusLane keep their centerline (A2 lane_type
//   VEHICLE / BIKE / BUS; WO TYPE_FREEWAY and TYPE_SURFACE_STREET -> vehicle lane, TYPE_BIKE_LANE
//   -> bike lane), counted as "map.lane_type.<native>-><shared>". Lanes of another type
//   ("map.lane.unknown_type_removed") or without centerline points ("map.lane.empty_removed") are
//   removed. Of the kept lanes, lane boundaries ("map.lane.boundaries_removed", one per lane that
//   had any), junction labels ("map.lane.intersection_label_removed") and the topology are dropped;
//   "map.lane.centerline_derived_from_boundaries" counts A2 centerlines the reader derived.
// - Crosswalks become their centre line (crosswalk_centre_line.h), "map.crosswalk.centre_line";
//   with both_directions (the public code's choice) the reversed line follows as a second element
//   with the same id, "map.crosswalk.reversed_copy_added". Outlines without a centre line are
//   removed, "map.crosswalk.degenerate_removed".
// - WO road lines, stop signs, speed bumps and driveways are removed ("map.road_line.removed",
//   "map.stop_sign.removed", "map.speed_bump.removed", "map.driveway.removed"). Road edges and A2
//   drivable areas belong to the evaluation map (evaluation_map.h).
// - With fit_pieces every element gets map_pieces.h's pieces; an element that cannot be fitted
//   keeps no pieces, "map.pieces_not_fitted".
// Elements are in the order lanes, crosswalks.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_PROTOCOL_MAP_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_PROTOCOL_MAP_H_

#include <vector>

#include "datasets/homogenize/homogenize_outcome.h"
#include "datasets/scene/dataset_id.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

struct ProtocolMapOptions {
  bool fit_pieces = true;
  bool crosswalks_both_directions = true;
};

std::vector<scene::MapElement> ConvertProtocolMap(const scene::RawMap& map,
                                                  scene::DatasetId dataset,
                                                  const ProtocolMapOptions& options,
                                                  DecisionCounts* decisions);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_PROTOCOL_MAP_H_
