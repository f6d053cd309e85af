// The two synthetic domains and what distinguishes them. `a2` mimics Argoverse 2 (110 steps,
// current 49, city streets with short lane segments, A2 noise level), `wo` mimics Waymo Open
// Motion (91 steps, current 10, denser traffic, longer lanes with more curvature variety, signals,
// box sizes, WO noise level). DomainConfig holds every number the generator draws from; the shift
// between the domains is the difference between the two configurations.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_DOMAIN_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_DOMAIN_H_

#include <string>

#include "absl/status/statusor.h"
#include "datasets/scene/dataset_id.h"

namespace trajbench::synthetic {

enum class Domain { kA2, kWo };

// "a2" or "wo".
std::string DomainName(Domain domain);

// Inverse of DomainName; InvalidArgument naming the string otherwise.
absl::StatusOr<Domain> ParseDomain(const std::string& name);

// The dataset the domain mimics (and whose native format it is written in).
scene::DatasetId DomainDataset(Domain domain);

struct DomainConfig {
  // Time axis.
  int num_steps = 0;
  int current_step = 0;
  double dt = 0.1;
  // Agents farther than this from the ego are not observed [m].
  double sensing_range = 0.0;
  // Road network: a junction of 3 or 4 arms, or a bend (2 arms, no junction).
  double bend_probability = 0.0;
  double three_arm_probability = 0.0;
  int min_lanes_per_direction = 1;
  int max_lanes_per_direction = 1;
  double min_lane_width = 3.5;
  double max_lane_width = 3.5;
  double arm_length = 0.0;
  double max_arm_curvature = 0.0;     // [1/m], drawn per arm
  double max_arm_angle_jitter = 0.0;  // [rad] around the regular spacing
  double bike_lane_probability = 0.0;
  double signal_probability = 0.0;  // else the junction is stop-controlled
  double min_speed_limit = 0.0;     // [m/s]
  double max_speed_limit = 0.0;
  // Traffic.
  double moving_vehicle_spacing = 0.0;  // mean extra gap between spawned vehicles [m]
  double parked_probability = 0.0;      // per arm side
  int max_pedestrians = 0;
  int max_cyclists = 0;
  int max_static_objects = 0;
  // Map export.
  double point_spacing = 0.0;        // centerline / polyline vertex spacing [m]
  double lane_segment_length = 0.0;  // arm lanes are stored in pieces of at most this length [m]
  // Map frame: the scene is placed at a random offset of at most this size [m].
  double max_map_offset = 0.0;
};

const DomainConfig& GetDomainConfig(Domain domain);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_DOMAIN_H_
