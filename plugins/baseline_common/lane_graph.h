// The scene's lanes (vehicle, bike and bus lanes of the view; crosswalks are left out) with
// successors inferred from geometry, since the view carries no connectivity: lane f follows lane e
// when f starts within kSuccessorGap of e's end and their headings there differ by less than
// kSuccessorHeading. Elements with fewer than two distinct finite points are skipped.
//
// Cost: lane start points are indexed in a uniform grid of cell kSuccessorGap, so each lane end
// looks only at the starts in its 3 x 3 cells. A lane keeps at most kMaxSuccessors successors (the
// nearest starts, ties by lane order). A view with more than kMaxLanes usable lanes throws
// plugin::Error(TRAJBENCH_INVALID_ARGUMENT) naming the scene and the count.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_LANE_GRAPH_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_LANE_GRAPH_H_

#include <vector>

#include "plugins/baseline_common/polyline.h"
#include "trajbench/plugin.hpp"

namespace trajbench::baselines {

inline constexpr double kSuccessorGap = 2.0;        // metres
inline constexpr double kSuccessorHeading = 0.785;  // radians (45 degrees)
inline constexpr int kMaxSuccessors = 8;
inline constexpr int kMaxLanes = 20000;

struct Lane {
  int element = 0;  // map element index in the view
  int type = TRAJBENCH_MAP_VEHICLE_LANE;
  Polyline centerline;
  std::vector<int> successors;  // indices into LaneGraph::lanes()
};

class LaneGraph {
 public:
  static LaneGraph FromScene(const plugin::Scene& scene);

  const std::vector<Lane>& lanes() const { return lanes_; }

 private:
  std::vector<Lane> lanes_;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_LANE_GRAPH_H_
