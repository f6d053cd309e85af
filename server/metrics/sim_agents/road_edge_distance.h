// Signed distance from box corners to the road edges, the Sim Agents map feature
// (reference/waymo.md section 4), with a bounding-volume tree over the segments (box_tree.h) so
// that a query touches only the segments that can be nearest. Negative on the road (left of a
// polyline), positive off it.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_ROAD_EDGE_DISTANCE_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_ROAD_EDGE_DISTANCE_H_

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "server/metrics/sim_agents/feature_options.h"
#include "server/metrics/sim_agents/sim_agents_log.h"

namespace trajbench::metrics {

class RoadEdgeIndex {
 public:
  // Polylines with fewer than 2 points are ignored; InvalidArgument when none is left.
  static absl::StatusOr<RoadEdgeIndex> Create(const std::vector<Polyline3f>& road_edges,
                                              const FeatureOptions& options = {});

  // The signed 2D distance of one point to the nearest segment (nearest by 3D distance with z
  // scaled by 3, as the reference does).
  float SignedDistance(const Eigen::Vector3f& point) const;

  // The object value: the maximum over the 4 bottom corners of the box (centre x, y, z, heading,
  // length, width, height; corners at z - height / 2).
  float BoxSignedDistance(float x, float y, float z, float heading, float length, float width,
                          float height) const;

  RoadEdgeIndex(RoadEdgeIndex&&) noexcept;
  RoadEdgeIndex& operator=(RoadEdgeIndex&&) noexcept;
  ~RoadEdgeIndex();

 private:
  struct Impl;
  explicit RoadEdgeIndex(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_ROAD_EDGE_DISTANCE_H_
