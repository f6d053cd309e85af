// Hand-built RawScenes for the homogenize tests. Timestamps are start + 0.1 k s; a track added by
// AddTrack moves at constant velocity, valid at every step, with the state at native step k:
// x = start.x + velocity.x * 0.1 k, y = start.y + velocity.y * 0.1 k, heading = atan2(vy, vx),
// (vx, vy) = velocity, and (WO only) a box of 4.5 x 2.0 x 1.5 m.
#ifndef TRAJBENCH_TESTS_UNIT_HOMOGENIZE_RAW_SCENE_BUILDER_H_
#define TRAJBENCH_TESTS_UNIT_HOMOGENIZE_RAW_SCENE_BUILDER_H_

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "datasets/scene/raw_scene.h"

namespace trajbench::homogenize::builder {

inline constexpr double kStep = 0.1;
inline constexpr double kBoxLength = 4.5;
inline constexpr double kBoxWidth = 2.0;
inline constexpr double kBoxHeight = 1.5;

// A scene without tracks or map: A2 110 steps, current step 49; WO 91 steps, current step 10.
inline scene::RawScene MakeScene(scene::DatasetId dataset, double start_seconds = 100.0) {
  scene::RawScene raw;
  raw.dataset = dataset;
  raw.scenario_id = dataset == scene::DatasetId::kWaymo ? "wo-test" : "a2-test";
  const int num_steps = dataset == scene::DatasetId::kWaymo ? 91 : 110;
  raw.current_step = dataset == scene::DatasetId::kWaymo ? 10 : 49;
  for (int k = 0; k < num_steps; ++k) raw.timestamps_seconds.push_back(start_seconds + kStep * k);
  return raw;
}

inline int NumSteps(const scene::RawScene& raw) {
  return static_cast<int>(raw.timestamps_seconds.size());
}

// The x, y of a track added with `start` and `velocity` at native step k.
inline Eigen::Vector2d PositionAt(const Eigen::Vector2d& start, const Eigen::Vector2d& velocity,
                                  int k) {
  return start + velocity * (kStep * k);
}

// Appends a track (see above) and returns its index.
inline int AddTrack(scene::RawScene* raw, const std::string& native_id, int64_t numeric_id,
                    scene::AgentType type, const std::string& native_type,
                    const Eigen::Vector2d& start, const Eigen::Vector2d& velocity) {
  scene::RawTrack track;
  track.native_id = native_id;
  track.numeric_id = numeric_id;
  track.type = type;
  track.native_type = native_type;
  const bool waymo = raw->dataset == scene::DatasetId::kWaymo;
  for (int k = 0; k < NumSteps(*raw); ++k) {
    scene::RawState state;
    state.valid = true;
    const Eigen::Vector2d position = PositionAt(start, velocity, k);
    state.x = position.x();
    state.y = position.y();
    state.heading = std::atan2(velocity.y(), velocity.x());
    state.vx = velocity.x();
    state.vy = velocity.y();
    if (waymo) {
      state.length = kBoxLength;
      state.width = kBoxWidth;
      state.height = kBoxHeight;
    }
    track.states.push_back(state);
  }
  raw->tracks.push_back(std::move(track));
  return static_cast<int>(raw->tracks.size()) - 1;
}

// A vehicle with numeric id `id` ("<id>" as native id; A2 "vehicle", WO "TYPE_VEHICLE").
inline int AddVehicle(scene::RawScene* raw, int64_t id, const Eigen::Vector2d& start,
                      const Eigen::Vector2d& velocity) {
  const bool waymo = raw->dataset == scene::DatasetId::kWaymo;
  return AddTrack(raw, std::to_string(id), id, scene::AgentType::kVehicle,
                  waymo ? "TYPE_VEHICLE" : "vehicle", start, velocity);
}

// Marks the state of `track` at native step `step` invalid (A2 style: zeros).
inline void Invalidate(scene::RawScene* raw, int track, int step) {
  raw->tracks[track].states[step] = scene::RawState{};
}

inline void AddTrackToPredict(scene::RawScene* raw, int track) {
  raw->tracks_to_predict.push_back({track, scene::WoDifficulty::kNone});
}

// x, y points at z = 0.
inline scene::MapPoints Points(const std::vector<Eigen::Vector2d>& xy) {
  scene::MapPoints points;
  for (const Eigen::Vector2d& p : xy) points.emplace_back(p.x(), p.y(), 0.0);
  return points;
}

// n points along the straight line from a to b.
inline scene::MapPoints Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, int n) {
  std::vector<Eigen::Vector2d> xy;
  for (int i = 0; i < n; ++i) xy.push_back(a + (b - a) * (static_cast<double>(i) / (n - 1)));
  return Points(xy);
}

}  // namespace trajbench::homogenize::builder

#endif  // TRAJBENCH_TESTS_UNIT_HOMOGENIZE_RAW_SCENE_BUILDER_H_
