// How a network lane is cut into the lane features a map stores: arm lanes into pieces of at most
// a given length, aligned across the lanes of one arm (the same fractions of the lane length, so
// that neighbouring pieces share their ends); connectors stay whole.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_LANE_PIECES_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_LANE_PIECES_H_

#include <utility>
#include <vector>

#include "datasets/synthetic/road_network.h"

namespace trajbench::synthetic {

// The number of pieces of every lane of `arm`.
int ArmPieceCount(const Arm& arm, double max_length);

// Arc-length ranges [from, to] along the lane's path, in travel order. For an arm lane, piece k in
// travel order of an outbound lane and piece (count - 1 - k) of an inbound lane cover the same
// stretch of the arm (piece index measured from the junction: ArmPieceIndex).
std::vector<std::pair<double, double>> LanePieceRanges(const RoadNetwork& network, int lane,
                                                       double max_length);

// For piece `k` (travel order) of arm lane `lane`: its index counted from the junction outwards.
int ArmPieceIndex(const RoadNetwork& network, int lane, int k, double max_length);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_LANE_PIECES_H_
