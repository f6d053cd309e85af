#include "datasets/synthetic/lane_pieces.h"

#include <algorithm>
#include <cmath>

namespace trajbench::synthetic {

int ArmPieceCount(const Arm& arm, double max_length) {
  return std::max(1, static_cast<int>(std::ceil(arm.length / max_length)));
}

std::vector<std::pair<double, double>> LanePieceRanges(const RoadNetwork& network, int lane,
                                                       double max_length) {
  const NetworkLane& l = network.lanes[lane];
  const double length = l.path.Length();
  if (l.connector) return {{0.0, length}};
  const int count = ArmPieceCount(network.arms[l.arm], max_length);
  std::vector<std::pair<double, double>> ranges;
  for (int k = 0; k < count; ++k) ranges.push_back({length * k / count, length * (k + 1) / count});
  return ranges;
}

int ArmPieceIndex(const RoadNetwork& network, int lane, int k, double max_length) {
  const NetworkLane& l = network.lanes[lane];
  const int count = ArmPieceCount(network.arms[l.arm], max_length);
  return l.inbound ? count - 1 - k : k;
}

}  // namespace trajbench::synthetic
