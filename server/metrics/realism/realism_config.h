// The Sim Agents realism configuration: per feature the likelihood estimator and its weight in the
// meta metric, for the challenge years 2023, 2024 and 2025 (reference/waymo.md section 4 table).
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_REALISM_CONFIG_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_REALISM_CONFIG_H_

#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "server/metrics/sim_agents/feature_options.h"

namespace trajbench::metrics {

struct HistogramEstimator {
  float min = 0.0f;
  float max = 1.0f;
  int bins = 10;
  float additive_smoothing = 0.1f;
  bool independent_timesteps = true;
};

struct BernoulliEstimator {
  float additive_smoothing = 0.001f;
};

struct RealismConfig {
  std::string name;  // "2023", "2024", "2025"
  HistogramEstimator linear_speed, linear_acceleration, angular_speed, angular_acceleration,
      distance_to_nearest_object, time_to_collision, distance_to_road_edge;
  BernoulliEstimator collision_indication, offroad_indication, traffic_light_violation;
  // Meta-metric weights, in the order of the Waymo result fields.
  float linear_speed_weight = 0.0f, linear_acceleration_weight = 0.0f, angular_speed_weight = 0.0f,
        angular_acceleration_weight = 0.0f, distance_to_nearest_object_weight = 0.0f,
        collision_indication_weight = 0.0f, time_to_collision_weight = 0.0f,
        distance_to_road_edge_weight = 0.0f, offroad_indication_weight = 0.0f,
        traffic_light_violation_weight = 0.0f;
  FeatureOptions features;
  // Quirk 1: NaN simulated samples (the padded last steps) are kept and land in the last bin.
  // false: they are dropped from the histogram.
  bool nan_samples_in_last_bin = true;
  // Quirk 4: TTC is scored for vehicles only. false: every evaluated object.
  bool time_to_collision_vehicles_only = true;
  // Quirk 6: the traffic-light likelihood is scored for vehicles only (the simulated rate counts
  // every evaluated object). false: every evaluated object.
  bool traffic_light_vehicles_only = true;
};

// "2023", "2024" or "2025"; NotFound naming the known configs otherwise.
absl::StatusOr<RealismConfig> RealismConfigByName(std::string_view name);
std::vector<std::string> RealismConfigNames();

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_REALISM_CONFIG_H_
