#include "plugins/baseline_common/candidate_paths.h"

#include <algorithm>
#include <cmath>

#include "plugins/baseline_common/angles.h"

namespace trajbench::baselines {
namespace {

// Bounds on the search so that a dense map cannot blow up the path count.
constexpr int kMaxPathLanes = 12;
constexpr int kMaxRawPathsPerStart = 16;
constexpr int kMaxStartLanes = 32;
// Successor points closer than this to the previous lane's end are dropped when concatenating.
constexpr double kJoinDistance = 0.5;

struct SearchContext {
  const LaneGraph& graph;
  int agent_type;
  double travel_distance;
  std::vector<std::vector<int>>& sequences;
};

void Extend(const SearchContext& context, std::vector<int>& sequence, double covered) {
  if (static_cast<int>(context.sequences.size()) >= kMaxRawPathsPerStart) return;
  const Lane& last = context.graph.lanes()[sequence.back()];
  bool extended = false;
  if (covered < context.travel_distance && static_cast<int>(sequence.size()) < kMaxPathLanes) {
    for (int next : last.successors) {
      const Lane& lane = context.graph.lanes()[next];
      if (!MayUseLane(context.agent_type, lane.type)) continue;
      if (std::find(sequence.begin(), sequence.end(), next) != sequence.end()) continue;
      sequence.push_back(next);
      Extend(context, sequence, covered + lane.centerline.length());
      sequence.pop_back();
      extended = true;
    }
  }
  if (!extended) context.sequences.push_back(sequence);
}

Polyline Concatenate(const LaneGraph& graph, const std::vector<int>& sequence) {
  std::vector<Eigen::Vector2d> points;
  for (int index : sequence) {
    for (const Eigen::Vector2d& point : graph.lanes()[index].centerline.points()) {
      if (!points.empty() && &point == &graph.lanes()[index].centerline.front() &&
          (point - points.back()).norm() < kJoinDistance) {
        continue;
      }
      points.push_back(point);
    }
  }
  return Polyline(points);
}

bool SameAs(const CandidatePath& a, const CandidatePath& b, double travel_distance) {
  for (double fraction : {0.5, 1.0}) {
    const double distance = fraction * travel_distance;
    const Eigen::Vector2d pa = a.path.At(a.start_s + distance).position;
    const Eigen::Vector2d pb = b.path.At(b.start_s + distance).position;
    if ((pa - pb).norm() > kDuplicateDistance) return false;
  }
  return true;
}

}  // namespace

bool FollowsLanes(int agent_type) {
  return agent_type == TRAJBENCH_AGENT_VEHICLE || agent_type == TRAJBENCH_AGENT_CYCLIST ||
         agent_type == TRAJBENCH_AGENT_MOTORCYCLIST || agent_type == TRAJBENCH_AGENT_BUS;
}

bool MayUseLane(int agent_type, int lane_type) {
  if (agent_type == TRAJBENCH_AGENT_CYCLIST) return true;
  return lane_type == TRAJBENCH_MAP_VEHICLE_LANE || lane_type == TRAJBENCH_MAP_BUS_LANE;
}

std::vector<CandidatePath> FindCandidatePaths(const LaneGraph& graph, const AgentState& state,
                                              double travel_distance, int max_paths) {
  std::vector<CandidatePath> candidates;
  if (!FollowsLanes(state.type) || max_paths < 1) return candidates;
  const double distance_goal = std::max(travel_distance, 1.0);
  const auto& lanes = graph.lanes();
  struct Start {
    int lane;
    Polyline::Projection projection;
    double heading_error;
    double log_plausibility;
  };
  std::vector<Start> starts;
  for (size_t lane = 0; lane < lanes.size(); ++lane) {
    if (!MayUseLane(state.type, lanes[lane].type)) continue;
    const Polyline::Projection projection = lanes[lane].centerline.Project(state.position);
    if (!(projection.distance <= kLaneSearchRadius)) continue;
    const double heading_error = WrapAngle(state.heading - projection.heading);
    if (!(std::abs(heading_error) <= kLaneSearchHeading)) continue;
    const double log_plausibility = -0.5 * std::pow(projection.lateral / kLateralSigma, 2) -
                                    0.5 * std::pow(heading_error / kHeadingSigma, 2);
    starts.push_back({static_cast<int>(lane), projection, heading_error, log_plausibility});
  }
  std::stable_sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) {
    return a.log_plausibility > b.log_plausibility;
  });
  if (starts.size() > static_cast<size_t>(kMaxStartLanes)) starts.resize(kMaxStartLanes);

  for (const Start& start : starts) {
    std::vector<std::vector<int>> sequences;
    std::vector<int> sequence = {start.lane};
    const SearchContext context{graph, state.type, distance_goal, sequences};
    Extend(context, sequence, lanes[start.lane].centerline.length() - start.projection.s);
    for (const std::vector<int>& lane_sequence : sequences) {
      CandidatePath candidate;
      candidate.path = Concatenate(graph, lane_sequence);
      if (candidate.path.empty()) continue;
      candidate.start_s = start.projection.s;
      candidate.lateral = start.projection.lateral;
      candidate.heading_error = start.heading_error;
      candidate.log_plausibility = start.log_plausibility;
      candidate.lanes = lane_sequence;
      candidates.push_back(std::move(candidate));
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const CandidatePath& a, const CandidatePath& b) {
                     return a.log_plausibility > b.log_plausibility;
                   });
  std::vector<CandidatePath> kept;
  for (CandidatePath& candidate : candidates) {
    if (static_cast<int>(kept.size()) >= max_paths) break;
    bool duplicate = false;
    for (const CandidatePath& other : kept) {
      duplicate = duplicate || SameAs(candidate, other, distance_goal);
    }
    if (!duplicate) kept.push_back(std::move(candidate));
  }
  return kept;
}

}  // namespace trajbench::baselines
