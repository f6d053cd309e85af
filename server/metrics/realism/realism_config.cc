#include "server/metrics/realism/realism_config.h"

#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace trajbench::metrics {
namespace {

// Every histogram of the challenge configs smooths with 0.1 and pools the time steps.
HistogramEstimator Histogram(float min, float max, int bins) {
  HistogramEstimator histogram;
  histogram.min = min;
  histogram.max = max;
  histogram.bins = bins;
  histogram.additive_smoothing = 0.1f;
  histogram.independent_timesteps = true;
  return histogram;
}

RealismConfig Config2023() {
  RealismConfig config;
  config.name = "2023";
  config.linear_speed = Histogram(0.0f, 35.0f, 10);
  config.linear_acceleration = Histogram(-15.0f, 15.0f, 10);
  config.angular_speed = Histogram(-31.5f, 31.5f, 10);
  config.angular_acceleration = Histogram(-31.5f, 31.5f, 10);
  config.distance_to_nearest_object = Histogram(-5.0f, 40.0f, 10);
  config.time_to_collision = Histogram(0.0f, 5.0f, 10);
  config.distance_to_road_edge = Histogram(-20.0f, 40.0f, 10);
  config.linear_speed_weight = 0.09f;
  config.linear_acceleration_weight = 0.09f;
  config.angular_speed_weight = 0.09f;
  config.angular_acceleration_weight = 0.09f;
  config.distance_to_nearest_object_weight = 0.09f;
  config.collision_indication_weight = 0.18f;
  config.time_to_collision_weight = 0.09f;
  config.distance_to_road_edge_weight = 0.09f;
  config.offroad_indication_weight = 0.18f;
  // The 2023 challenge had no traffic-light feature: weight 0 leaves it out of the meta metric.
  config.traffic_light_violation_weight = 0.0f;
  return config;
}

RealismConfig Config2024() {
  RealismConfig config;
  config.name = "2024";
  config.linear_speed = Histogram(0.0f, 25.0f, 10);
  config.linear_acceleration = Histogram(-12.0f, 12.0f, 11);
  config.angular_speed = Histogram(-0.628f, 0.628f, 11);
  config.angular_acceleration = Histogram(-3.14f, 3.14f, 11);
  config.distance_to_nearest_object = Histogram(-5.0f, 40.0f, 10);
  config.time_to_collision = Histogram(0.0f, 5.0f, 10);
  config.distance_to_road_edge = Histogram(-20.0f, 40.0f, 10);
  config.linear_speed_weight = 0.05f;
  config.linear_acceleration_weight = 0.05f;
  config.angular_speed_weight = 0.05f;
  config.angular_acceleration_weight = 0.05f;
  config.distance_to_nearest_object_weight = 0.10f;
  config.collision_indication_weight = 0.25f;
  config.time_to_collision_weight = 0.10f;
  config.distance_to_road_edge_weight = 0.10f;
  config.offroad_indication_weight = 0.25f;
  config.traffic_light_violation_weight = 0.0f;
  return config;
}

RealismConfig Config2025() {
  RealismConfig config = Config2024();
  config.name = "2025";
  config.distance_to_road_edge_weight = 0.05f;
  config.traffic_light_violation_weight = 0.05f;
  return config;
}

}  // namespace

std::vector<std::string> RealismConfigNames() { return {"2023", "2024", "2025"}; }

absl::StatusOr<RealismConfig> RealismConfigByName(std::string_view name) {
  if (name == "2023") return Config2023();
  if (name == "2024") return Config2024();
  if (name == "2025") return Config2025();
  return absl::NotFoundError(
      absl::StrCat("unknown Sim Agents realism config \"", std::string(name),
                   "\"; known: ", absl::StrJoin(RealismConfigNames(), ", ")));
}

}  // namespace trajbench::metrics
