// Named switches for the places where the Waymo Sim Agents reference (reference/waymo.md section
// 8) does something that looks unintended. The defaults reproduce the reference, so that scores
// equal the official ones; each switch gives the corrected reading.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_FEATURE_OPTIONS_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_FEATURE_OPTIONS_H_

namespace trajbench::metrics {

struct FeatureOptions {
  // Quirk 5: the neighbouring-segment lookup of a cyclic road edge wraps around only for the
  // longest polyline; the others use the plain side sign. false: every cyclic polyline wraps.
  bool road_edge_cyclic_longest_only = true;
  // Quirk 6: the nearest-lane distance of the traffic-light check uses |(p - s) + t (e - s)|.
  // false: the point-to-segment distance |(p - s) - t (e - s)|.
  bool traffic_light_plus_distance = true;
  // Quirk 6: a lane segment is eligible when its start point is valid (the last point of a
  // shorter lane joins the zero padding). false: only segments inside the lane.
  bool traffic_light_start_point_mask = true;
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_FEATURE_OPTIONS_H_
