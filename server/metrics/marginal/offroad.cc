#include "server/metrics/marginal/offroad.h"

#include <vector>

#include "datasets/scene/status_macros.h"
#include "server/metrics/sim_agents/road_edge_distance.h"

namespace trajbench::metrics {

absl::StatusOr<std::optional<PairCount>> CountOffroad(const scene::Scene& scene,
                                                      const Prediction& prediction,
                                                      std::span<const int> modes,
                                                      std::span<const int> agents,
                                                      std::span<const int> slots) {
  std::vector<Polyline3f> edges;
  for (const scene::MapElement& edge : scene.truth.map.road_edges) {
    if (edge.polyline.size() < 2) continue;
    Polyline3f points;
    points.reserve(static_cast<size_t>(edge.polyline.size()));
    for (const Eigen::Vector2d& p : edge.polyline.points()) {
      points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f);
    }
    edges.push_back(std::move(points));
  }
  if (edges.empty()) return std::nullopt;
  TRAJBENCH_ASSIGN_OR_RETURN(const RoadEdgeIndex index, RoadEdgeIndex::Create(edges));

  PairCount count;
  for (int mode : modes) {
    for (size_t i = 0; i < agents.size(); ++i) {
      const scene::AgentFuture& box = scene.truth.agents[agents[i]];
      ++count.pairs;
      for (int t = 0; t < prediction.num_steps; ++t) {
        const float distance =
            index.BoxSignedDistance(static_cast<float>(prediction.x(mode, slots[i], t)),
                                    static_cast<float>(prediction.y(mode, slots[i], t)), 0.0f,
                                    static_cast<float>(prediction.heading(mode, slots[i], t)),
                                    static_cast<float>(box.length), static_cast<float>(box.width),
                                    static_cast<float>(box.height));
        if (distance > 0.0f) {
          ++count.hits;
          break;
        }
      }
    }
  }
  return count;
}

}  // namespace trajbench::metrics
