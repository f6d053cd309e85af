#include "server/metrics/sim_agents/trajectory_features.h"

#include <cmath>
#include <span>
#include <string>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/metrics/sim_agents/box_distance.h"
#include "server/metrics/sim_agents/kinematics.h"
#include "server/metrics/sim_agents/nearest_object_distance.h"
#include "server/metrics/sim_agents/road_edge_distance.h"
#include "server/metrics/sim_agents/scene_trajectories.h"
#include "server/metrics/sim_agents/time_to_collision.h"
#include "server/metrics/sim_agents/traffic_light_violation.h"

// Assembly of the per-step features: each scene (the log, or the logged history followed by one
// rollout) is laid out object-major once, the features are computed at every future step of the
// evaluated objects, and the masks come from the logged future validity. Interaction partners are
// scanned in log order, so an exact tie in the time-to-collision gap picks the lower log index
// (the reference lists the evaluated objects first; only exact ties can differ).
namespace trajbench::metrics {
namespace {

std::string Where(const SimAgentsLog& log) { return absl::StrCat("scenario ", log.scenario_id); }

absl::Status ValidateLog(const SimAgentsLog& log) {
  if (!(log.dt > 0.0f) || !std::isfinite(log.dt)) {
    return absl::InvalidArgumentError(absl::StrCat(Where(log), ": dt must be positive"));
  }
  if (log.current_step < 0 || log.num_future_steps < 1) {
    return absl::InvalidArgumentError(absl::StrCat(Where(log), ": current_step ", log.current_step,
                                                   " must be >= 0 and ", "num_future_steps ",
                                                   log.num_future_steps, " >= 1"));
  }
  const size_t steps = static_cast<size_t>(log.num_steps());
  for (const SimAgentsObject& object : log.objects) {
    const std::string where = absl::StrCat(Where(log), " object ", object.id);
    if (object.x.size() != steps || object.y.size() != steps || object.z.size() != steps ||
        object.heading.size() != steps || object.valid.size() != steps) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": x, y, z, heading and valid must have ", steps, " entries"));
    }
    for (const float size : {object.length, object.width, object.height}) {
      if (!std::isfinite(size) || size < 0.0f) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": box length, width and height must be finite and >= 0"));
      }
    }
    for (size_t s = 0; s < steps; ++s) {
      if (!object.valid[s]) continue;
      if (!std::isfinite(object.x[s]) || !std::isfinite(object.y[s]) ||
          !std::isfinite(object.z[s]) || !std::isfinite(object.heading[s])) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, " step ", s, ": non-finite state at a valid step"));
      }
    }
  }
  if (!log.signal_states.empty() && log.signal_states.size() != steps) {
    return absl::InvalidArgumentError(absl::StrCat(Where(log), ": signal_states has ",
                                                   log.signal_states.size(),
                                                   " steps, expected 0 or ", steps));
  }
  return absl::OkStatus();
}

absl::Status ValidateRollouts(const SimAgentsLog& log, const SimAgentsRollouts& rollouts) {
  if (rollouts.num_rollouts < 1 || rollouts.num_objects != log.num_objects() ||
      rollouts.num_future_steps != log.num_future_steps) {
    return absl::InvalidArgumentError(absl::StrCat(
        Where(log), ": rollouts have ", rollouts.num_rollouts, " rollouts x ", rollouts.num_objects,
        " objects x ", rollouts.num_future_steps, " steps; expected >= 1 rollouts x ",
        log.num_objects(), " objects x ", log.num_future_steps, " steps"));
  }
  const size_t expected = static_cast<size_t>(rollouts.num_rollouts) *
                          static_cast<size_t>(rollouts.num_objects) *
                          static_cast<size_t>(rollouts.num_future_steps);
  const std::pair<const char*, const std::vector<float>*> fields[] = {
      {"x", &rollouts.x}, {"y", &rollouts.y}, {"z", &rollouts.z}, {"heading", &rollouts.heading}};
  for (const auto& [name, values] : fields) {
    if (values->size() != expected) {
      return absl::InvalidArgumentError(absl::StrCat(Where(log), ": rollout field ", name, " has ",
                                                     values->size(), " values, expected ",
                                                     expected));
    }
    for (size_t i = 0; i < expected; ++i) {
      if (std::isfinite((*values)[i])) continue;
      const size_t t = i % rollouts.num_future_steps;
      const size_t o = (i / rollouts.num_future_steps) % rollouts.num_objects;
      const size_t r = i / rollouts.num_future_steps / rollouts.num_objects;
      return absl::InvalidArgumentError(absl::StrCat(Where(log), " rollout ", r, " object ",
                                                     log.objects[o].id, " future step ", t,
                                                     ": non-finite ", name));
    }
  }
  return absl::OkStatus();
}

// The log as a scene: every step from the log, logged validity, current-step box sizes.
SceneTrajectories LogScene(const SimAgentsLog& log) {
  SceneTrajectories scene;
  scene.num_objects = log.num_objects();
  scene.num_steps = log.num_steps();
  const size_t cells = static_cast<size_t>(scene.num_objects) * scene.num_steps;
  scene.x.resize(cells);
  scene.y.resize(cells);
  scene.z.resize(cells);
  scene.heading.resize(cells);
  scene.valid.resize(cells);
  for (int o = 0; o < scene.num_objects; ++o) {
    const SimAgentsObject& object = log.objects[o];
    for (int s = 0; s < scene.num_steps; ++s) {
      const size_t k = scene.Index(o, s);
      scene.x[k] = object.x[s];
      scene.y[k] = object.y[s];
      scene.z[k] = object.z[s];
      scene.heading[k] = object.heading[s];
      scene.valid[k] = object.valid[s];
    }
    scene.length.push_back(object.length);
    scene.width.push_back(object.width);
    scene.height.push_back(object.height);
  }
  return scene;
}

// Replaces the future of every object by rollout r, valid at every future step (the history
// keeps the logged states and validity).
void SetRolloutFuture(const SimAgentsLog& log, const SimAgentsRollouts& rollouts, int r,
                      SceneTrajectories* scene) {
  const int first = log.current_step + 1;
  for (int o = 0; o < scene->num_objects; ++o) {
    for (int t = 0; t < log.num_future_steps; ++t) {
      const size_t from = rollouts.Index(r, o, t);
      const size_t to = scene->Index(o, first + t);
      scene->x[to] = rollouts.x[from];
      scene->y[to] = rollouts.y[from];
      scene->z[to] = rollouts.z[from];
      scene->heading[to] = rollouts.heading[from];
      scene->valid[to] = 1;
    }
  }
}

// One object's series, gathered from the step-major scene.
struct ObjectSeries {
  std::vector<float> x, y, z, heading;
  std::vector<uint8_t> valid;

  void Gather(const SceneTrajectories& scene, int object) {
    const size_t steps = static_cast<size_t>(scene.num_steps);
    x.resize(steps);
    y.resize(steps);
    z.resize(steps);
    heading.resize(steps);
    valid.resize(steps);
    for (int s = 0; s < scene.num_steps; ++s) {
      const size_t k = scene.Index(object, s);
      x[s] = scene.x[k];
      y[s] = scene.y[k];
      z[s] = scene.z[k];
      heading[s] = scene.heading[k];
      valid[s] = scene.valid[k];
    }
  }
};

// Everything the per-rollout computation reuses.
struct FeatureContext {
  const SimAgentsLog* log = nullptr;
  RoadEdgeIndex road_edges;
  TrafficLightViolationChecker traffic_lights;
  RoundedBoxShapes shapes;
  // Scratch buffers, sized once.
  std::vector<float> planar_speeds;
  ObjectSeries series;
  KinematicFeatures kinematics;
  std::vector<uint8_t> violations;
};

TrajectoryFeatures EmptyFeatures(const SimAgentsLog& log, int num_rollouts) {
  TrajectoryFeatures features;
  features.num_rollouts = num_rollouts;
  features.num_steps = log.num_future_steps;
  for (int o = 0; o < log.num_objects(); ++o) {
    if (log.objects[o].evaluated) features.evaluated.push_back(o);
  }
  features.num_evaluated = static_cast<int>(features.evaluated.size());
  const size_t cells = static_cast<size_t>(num_rollouts) * features.num_evaluated *
                       static_cast<size_t>(features.num_steps);
  for (std::vector<float>* values :
       {&features.linear_speed, &features.linear_acceleration, &features.angular_speed,
        &features.angular_acceleration, &features.distance_to_nearest_object,
        &features.time_to_collision, &features.distance_to_road_edge}) {
    values->assign(cells, 0.0f);
  }
  for (std::vector<uint8_t>* flags :
       {&features.collision, &features.offroad, &features.traffic_light_violation}) {
    flags->assign(cells, 0);
  }
  // Masks from the logged future validity.
  const int first = log.current_step + 1;
  const int steps = features.num_steps;
  std::vector<uint8_t> speed_valid, acceleration_valid;
  for (const int o : features.evaluated) {
    const std::span<const uint8_t> future(log.objects[o].valid.data() + first,
                                          static_cast<size_t>(steps));
    ComputeKinematicValidity(future, &speed_valid, &acceleration_valid);
    features.log_valid.insert(features.log_valid.end(), future.begin(), future.end());
    features.speed_valid.insert(features.speed_valid.end(), speed_valid.begin(), speed_valid.end());
    features.acceleration_valid.insert(features.acceleration_valid.end(),
                                       acceleration_valid.begin(), acceleration_valid.end());
  }
  return features;
}

// Features of the evaluated objects in one scene (one rollout, or the log), row r.
void ComputeRolloutRows(const SceneTrajectories& scene, int r, FeatureContext* context,
                        TrajectoryFeatures* features) {
  const SimAgentsLog& log = *context->log;
  const int first = log.current_step + 1;
  const size_t steps = static_cast<size_t>(scene.num_steps);
  ComputePlanarSpeeds(scene, log.dt, &context->planar_speeds);
  for (int e = 0; e < features->num_evaluated; ++e) {
    const int o = features->evaluated[e];
    ObjectSeries& series = context->series;
    series.Gather(scene, o);
    ComputeKinematicFeatures(series.x, series.y, series.z, series.heading, log.dt,
                             &context->kinematics);
    context->violations.assign(steps, 0);
    context->traffic_lights.Violations(series.x, series.y, series.valid, first,
                                       context->violations);
    for (int t = 0; t < features->num_steps; ++t) {
      const int step = first + t;
      const size_t cell = features->Index(r, e, t);
      features->linear_speed[cell] = context->kinematics.linear_speed[step];
      features->linear_acceleration[cell] = context->kinematics.linear_acceleration[step];
      features->angular_speed[cell] = context->kinematics.angular_speed[step];
      features->angular_acceleration[cell] = context->kinematics.angular_acceleration[step];
      const float distance = DistanceToNearestObject(scene, context->shapes, o, step);
      features->distance_to_nearest_object[cell] = distance;
      features->collision[cell] = distance < 0.0f ? 1 : 0;
      features->time_to_collision[cell] = TimeToCollision(scene, context->planar_speeds, o, step);
      const size_t k = scene.Index(o, step);
      const float road = scene.valid[k] ? context->road_edges.BoxSignedDistance(
                                              scene.x[k], scene.y[k], scene.z[k], scene.heading[k],
                                              scene.length[o], scene.width[o], scene.height[o])
                                        : -kSentinelDistance;
      features->distance_to_road_edge[cell] = road;
      features->offroad[cell] = road > 0.0f ? 1 : 0;
      features->traffic_light_violation[cell] = context->violations[step];
    }
  }
}

absl::StatusOr<FeatureContext> MakeContext(const SimAgentsLog& log, const SceneTrajectories& scene,
                                           const FeatureOptions& options) {
  absl::StatusOr<RoadEdgeIndex> road_edges = RoadEdgeIndex::Create(log.road_edges, options);
  if (!road_edges.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat(Where(log), ": ", std::string(road_edges.status().message())));
  }
  return FeatureContext{&log,
                        *std::move(road_edges),
                        TrafficLightViolationChecker(log, options),
                        ComputeRoundedBoxShapes(scene, kCornerRoundingFactor),
                        {},
                        {},
                        {},
                        {}};
}

}  // namespace

absl::StatusOr<TrajectoryFeatures> ComputeLogFeatures(const SimAgentsLog& log,
                                                      const FeatureOptions& options) {
  if (absl::Status status = ValidateLog(log); !status.ok()) return status;
  const SceneTrajectories scene = LogScene(log);
  absl::StatusOr<FeatureContext> context = MakeContext(log, scene, options);
  if (!context.ok()) return context.status();
  TrajectoryFeatures features = EmptyFeatures(log, 1);
  ComputeRolloutRows(scene, 0, &*context, &features);
  return features;
}

absl::StatusOr<TrajectoryFeatures> ComputeSimulatedFeatures(const SimAgentsLog& log,
                                                            const SimAgentsRollouts& rollouts,
                                                            const FeatureOptions& options) {
  if (absl::Status status = ValidateLog(log); !status.ok()) return status;
  if (absl::Status status = ValidateRollouts(log, rollouts); !status.ok()) return status;
  SceneTrajectories scene = LogScene(log);
  absl::StatusOr<FeatureContext> context = MakeContext(log, scene, options);
  if (!context.ok()) return context.status();
  TrajectoryFeatures features = EmptyFeatures(log, rollouts.num_rollouts);
  for (int r = 0; r < rollouts.num_rollouts; ++r) {
    SetRolloutFuture(log, rollouts, r, &scene);
    ComputeRolloutRows(scene, r, &*context, &features);
  }
  return features;
}

}  // namespace trajbench::metrics
