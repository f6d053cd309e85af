// Lane paths an agent may follow. Start lanes are those whose centreline passes within
// kLaneSearchRadius of the agent with a tangent within kLaneSearchHeading of its heading; from the
// projected point each path follows geometric successors (LaneGraph) until it covers the requested
// travel distance, branching at splits, never revisiting a lane. Paths are scored by plausibility
// (log weight -0.5 (lateral / kLateralSigma)^2 - 0.5 (heading error / kHeadingSigma)^2), sorted
// best first, de-duplicated (two paths whose points at half and at the full travel distance are
// both within kDuplicateDistance are one) and capped at max_paths.
// Agents that do not use lanes (pedestrians, static, other, unknown) get no path.
// Bounded on any map, cycles and ring roads included: at most the 32 most plausible start lanes,
// a path never holds a lane twice and at most 12 lanes, at most 16 raw paths per start lane, and
// LaneGraph caps the successors per lane.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_CANDIDATE_PATHS_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_CANDIDATE_PATHS_H_

#include <vector>

#include "plugins/baseline_common/agent_state.h"
#include "plugins/baseline_common/lane_graph.h"
#include "plugins/baseline_common/polyline.h"

namespace trajbench::baselines {

inline constexpr double kLaneSearchRadius = 3.0;     // metres
inline constexpr double kLaneSearchHeading = 0.785;  // radians (45 degrees)
inline constexpr double kLateralSigma = 1.0;         // metres
inline constexpr double kHeadingSigma = 0.35;        // radians
inline constexpr double kDuplicateDistance = 1.0;    // metres

struct CandidatePath {
  Polyline path;         // the concatenated centrelines
  double start_s = 0.0;  // arc length of the agent's projection on `path`
  double lateral = 0.0;  // the agent's signed offset from the centreline (left positive)
  double heading_error = 0.0;
  double log_plausibility = 0.0;
  std::vector<int> lanes;  // indices into LaneGraph::lanes(), in travel order
};

// Whether agents of this TRAJBENCH_AGENT_* type follow lanes, and which lane types they may use.
bool FollowsLanes(int agent_type);
bool MayUseLane(int agent_type, int lane_type);

std::vector<CandidatePath> FindCandidatePaths(const LaneGraph& graph, const AgentState& state,
                                              double travel_distance, int max_paths);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_CANDIDATE_PATHS_H_
