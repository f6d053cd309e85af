// Builders for small hand-made WO-like scenes and predictions used by the waymo_motion tests.
// SmallConfig mirrors the configuration of the reference's synthetic motion tests: track and
// prediction at 10 Hz, current step 0, 4 future steps (so a trajectory has 4 points, point i at
// track step i + 1), one measurement step at point 3 labelled "0.4s", no speed scaling.
#ifndef TRAJBENCH_TESTS_UNIT_METRICS_WAYMO_MOTION_SYNTHETIC_MOTION_SCENE_H_
#define TRAJBENCH_TESTS_UNIT_METRICS_WAYMO_MOTION_SYNTHETIC_MOTION_SCENE_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/scene/raw_scene.h"
#include "datasets/waymo/motion_submission.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"

namespace trajbench::metrics::testing {

inline MotionMetricsConfig SmallConfig() {
  MotionMetricsConfig config;
  config.track_steps_per_second = 10;
  config.prediction_steps_per_second = 10;
  config.current_step = 0;
  config.future_steps = 4;
  config.speed_scale_lower = 1.0;
  config.speed_scale_upper = 1.0;
  config.measurement_steps = {{3, 1.0, 2.0, "0.4s"}};
  return config;
}

struct StateSpec {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double vx = 0.0;
  double vy = 0.0;
  bool valid = true;
};

inline scene::RawTrack MakeTrack(int64_t id, scene::AgentType type,
                                 const std::vector<StateSpec>& states, double length = 0.0,
                                 double width = 0.0) {
  scene::RawTrack track;
  track.native_id = std::to_string(id);
  track.numeric_id = id;
  track.type = type;
  for (const StateSpec& spec : states) {
    scene::RawState state;
    state.valid = spec.valid;
    state.x = spec.x;
    state.y = spec.y;
    state.heading = spec.heading;
    state.vx = spec.vx;
    state.vy = spec.vy;
    state.length = length;
    state.width = width;
    state.height = 1.5;
    track.states.push_back(state);
  }
  return track;
}

// A WO scene "test" with 5 timestamps 0.1 .. 0.5 s, current step 0, the given tracks, and the
// given track indices to predict.
inline scene::RawScene MakeScene(std::vector<scene::RawTrack> tracks,
                                 const std::vector<int>& to_predict) {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kWaymo;
  raw.scenario_id = "test";
  raw.timestamps_seconds = {0.1, 0.2, 0.3, 0.4, 0.5};
  raw.current_step = 0;
  raw.tracks = std::move(tracks);
  for (int index : to_predict) {
    raw.tracks_to_predict.push_back({index, scene::WoDifficulty::kLevel1});
  }
  return raw;
}

inline waymo::MotionScoredTrajectory Trajectory(float confidence, std::vector<float> x,
                                                std::vector<float> y) {
  return waymo::MotionScoredTrajectory{confidence, std::move(x), std::move(y)};
}

}  // namespace trajbench::metrics::testing

#endif  // TRAJBENCH_TESTS_UNIT_METRICS_WAYMO_MOTION_SYNTHETIC_MOTION_SCENE_H_
