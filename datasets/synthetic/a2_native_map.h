// The synthetic road network as an A2 map stores it: lane segments (vehicle / bike) cut into
// pieces of at most DomainConfig::lane_segment_length, each with a stored centerline (z = 0,
// spacing about point_spacing), left / right boundaries with mark types, is_intersection on
// connectors, predecessors / successors and one same-direction neighbour per side; pedestrian
// crossings (4-vertex polygons from two edges); drivable areas (one outline per arm and one for the
// junction). No road edges, road lines, stop signs, signals or speed bumps.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_A2_NATIVE_MAP_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_A2_NATIVE_MAP_H_

#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/map_frame.h"
#include "datasets/synthetic/native_map.h"
#include "datasets/synthetic/random.h"
#include "datasets/synthetic/road_network.h"

namespace trajbench::synthetic {

NativeMap BuildA2Map(const RoadNetwork& network, const DomainConfig& config, const MapFrame& frame,
                     Rng& rng);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_A2_NATIVE_MAP_H_
