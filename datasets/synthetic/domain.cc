#include "datasets/synthetic/domain.h"

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::synthetic {
namespace {

DomainConfig MakeA2Config() {
  DomainConfig c;
  c.num_steps = 110;
  c.current_step = 49;
  c.sensing_range = 60.0;
  c.bend_probability = 0.15;
  c.three_arm_probability = 0.3;
  c.min_lanes_per_direction = 1;
  c.max_lanes_per_direction = 2;
  c.min_lane_width = 3.2;
  c.max_lane_width = 3.7;
  c.arm_length = 150.0;
  c.max_arm_curvature = 1.0 / 400.0;
  c.max_arm_angle_jitter = 0.12;
  c.bike_lane_probability = 0.35;
  c.signal_probability = 0.7;
  c.min_speed_limit = 9.0;
  c.max_speed_limit = 13.5;
  c.moving_vehicle_spacing = 28.0;
  c.parked_probability = 0.5;
  c.max_pedestrians = 12;
  c.max_cyclists = 3;
  c.max_static_objects = 8;
  c.point_spacing = 1.5;
  c.lane_segment_length = 20.0;
  c.max_map_offset = 4000.0;
  return c;
}

DomainConfig MakeWoConfig() {
  DomainConfig c;
  c.num_steps = 91;
  c.current_step = 10;
  c.sensing_range = 80.0;
  c.bend_probability = 0.2;
  c.three_arm_probability = 0.35;
  c.min_lanes_per_direction = 1;
  c.max_lanes_per_direction = 3;
  c.min_lane_width = 3.4;
  c.max_lane_width = 4.0;
  c.arm_length = 170.0;
  c.max_arm_curvature = 1.0 / 120.0;
  c.max_arm_angle_jitter = 0.3;
  c.bike_lane_probability = 0.25;
  c.signal_probability = 0.75;
  c.min_speed_limit = 11.0;
  c.max_speed_limit = 20.0;
  c.moving_vehicle_spacing = 18.0;
  c.parked_probability = 0.7;
  c.max_pedestrians = 16;
  c.max_cyclists = 4;
  c.max_static_objects = 2;
  c.point_spacing = 0.5;
  c.lane_segment_length = 45.0;
  c.max_map_offset = 9000.0;
  return c;
}

}  // namespace

std::string DomainName(Domain domain) { return domain == Domain::kA2 ? "a2" : "wo"; }

absl::StatusOr<Domain> ParseDomain(const std::string& name) {
  if (name == "a2") return Domain::kA2;
  if (name == "wo") return Domain::kWo;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown synthetic domain \"", name, "\" (expected \"a2\" or \"wo\")"));
}

scene::DatasetId DomainDataset(Domain domain) {
  return domain == Domain::kA2 ? scene::DatasetId::kArgoverse2 : scene::DatasetId::kWaymo;
}

const DomainConfig& GetDomainConfig(Domain domain) {
  static const DomainConfig a2 = MakeA2Config();
  static const DomainConfig wo = MakeWoConfig();
  return domain == Domain::kA2 ? a2 : wo;
}

}  // namespace trajbench::synthetic
