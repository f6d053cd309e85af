// The synthetic road network as a WO Scenario stores it: lane centers (0.5 m spacing, z on the
// ground) cut into pieces of at most DomainConfig::lane_segment_length, with speed limits (whole
// multiples of 5 mph), entry / exit lanes, left / right boundary segments pointing at the road
// lines and road edges beside them, and same-direction neighbours with index ranges; road lines
// (centre double yellow, broken white between lanes, solid white at the outer lane and bike lane),
// road edges (both sides of every arm plus the junction corners; the road lies to the left of each
// edge), crosswalk polygons, stop signs at stop-controlled junctions (one per arm, naming its
// inbound lanes), occasional speed bumps and driveways. WoSignalStates gives the dynamic map
// states: at a signalized junction one state per vehicle connector per step (arrow states on left
// turns), its stop point at the connector's start; elsewhere empty states.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_WO_NATIVE_MAP_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_WO_NATIVE_MAP_H_

#include <vector>

#include "datasets/scene/raw_scene.h"
#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/map_frame.h"
#include "datasets/synthetic/native_map.h"
#include "datasets/synthetic/random.h"
#include "datasets/synthetic/road_network.h"
#include "datasets/synthetic/signal_plan.h"

namespace trajbench::synthetic {

NativeMap BuildWoMap(const RoadNetwork& network, const DomainConfig& config, const MapFrame& frame,
                     Rng& rng);

std::vector<scene::RawDynamicMapState> WoSignalStates(const RoadNetwork& network,
                                                      const NativeMap& map,
                                                      const SignalPlan& signals,
                                                      const MapFrame& frame, int num_steps,
                                                      double dt);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_WO_NATIVE_MAP_H_
