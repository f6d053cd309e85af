// Test helpers for the synthetic scenes: field-by-field scene comparison with a tolerance for the
// values a format stores as float32, oriented-box overlap by separating axes, and the distance
// from a point to the nearest lane centerline.
#ifndef TRAJBENCH_TESTS_UNIT_SYNTHETIC_SCENE_CHECKS_H_
#define TRAJBENCH_TESTS_UNIT_SYNTHETIC_SCENE_CHECKS_H_

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::synthetic::checks {

inline void ExpectPointsNear(const scene::MapPoints& a, const scene::MapPoints& b, double tol,
                             const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_LE((a[i] - b[i]).cwiseAbs().maxCoeff(), tol) << what << " point " << i;
  }
}

inline void ExpectStateNear(const scene::RawState& a, const scene::RawState& b, double float_tol,
                            const std::string& what) {
  ASSERT_EQ(a.valid, b.valid) << what;
  ASSERT_EQ(a.x, b.x) << what;
  ASSERT_EQ(a.y, b.y) << what;
  ASSERT_EQ(a.z, b.z) << what;
  ASSERT_NEAR(a.heading, b.heading, float_tol) << what;
  ASSERT_NEAR(a.vx, b.vx, float_tol) << what;
  ASSERT_NEAR(a.vy, b.vy, float_tol) << what;
  ASSERT_NEAR(a.length, b.length, float_tol) << what;
  ASSERT_NEAR(a.width, b.width, float_tol) << what;
  ASSERT_NEAR(a.height, b.height, float_tol) << what;
}

inline void ExpectLaneNear(const scene::RawLane& a, const scene::RawLane& b, double tol,
                           const std::string& what) {
  ASSERT_EQ(a.id, b.id) << what;
  ASSERT_EQ(a.type, b.type) << what;
  ASSERT_EQ(a.wo_type, b.wo_type) << what;
  ASSERT_EQ(a.centerline_source, b.centerline_source) << what;
  ExpectPointsNear(a.centerline, b.centerline, tol, absl::StrCat(what, " centerline"));
  ExpectPointsNear(a.left_boundary, b.left_boundary, tol, absl::StrCat(what, " left_boundary"));
  ExpectPointsNear(a.right_boundary, b.right_boundary, tol, absl::StrCat(what, " right_boundary"));
  ASSERT_EQ(a.left_mark_type, b.left_mark_type) << what;
  ASSERT_EQ(a.right_mark_type, b.right_mark_type) << what;
  ASSERT_EQ(a.left_boundaries.size(), b.left_boundaries.size()) << what;
  ASSERT_EQ(a.right_boundaries.size(), b.right_boundaries.size()) << what;
  for (size_t i = 0; i < a.left_boundaries.size(); ++i) {
    ASSERT_EQ(a.left_boundaries[i].boundary_feature_id, b.left_boundaries[i].boundary_feature_id);
    ASSERT_EQ(a.left_boundaries[i].lane_end_index, b.left_boundaries[i].lane_end_index);
    ASSERT_EQ(a.left_boundaries[i].boundary_type, b.left_boundaries[i].boundary_type);
  }
  ASSERT_EQ(a.speed_limit.has_value(), b.speed_limit.has_value()) << what;
  if (a.speed_limit) {
    ASSERT_NEAR(*a.speed_limit, *b.speed_limit, 1e-9) << what;
  }
  ASSERT_EQ(a.interpolating, b.interpolating) << what;
  ASSERT_EQ(a.is_intersection, b.is_intersection) << what;
  ASSERT_EQ(a.predecessors, b.predecessors) << what;
  ASSERT_EQ(a.successors, b.successors) << what;
  ASSERT_EQ(a.left_neighbors.size(), b.left_neighbors.size()) << what;
  ASSERT_EQ(a.right_neighbors.size(), b.right_neighbors.size()) << what;
  for (size_t i = 0; i < a.left_neighbors.size(); ++i) {
    ASSERT_EQ(a.left_neighbors[i].feature_id, b.left_neighbors[i].feature_id) << what;
    ASSERT_EQ(a.left_neighbors[i].self_end_index, b.left_neighbors[i].self_end_index) << what;
    ASSERT_EQ(a.left_neighbors[i].boundaries.size(), b.left_neighbors[i].boundaries.size());
  }
}

template <typename Feature>
void ExpectPolylineFeaturesNear(const std::vector<Feature>& a, const std::vector<Feature>& b,
                                double tol, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].id, b[i].id) << what << " " << i;
    ASSERT_EQ(a[i].type, b[i].type) << what << " " << i;
    ExpectPointsNear(a[i].polyline, b[i].polyline, tol, absl::StrCat(what, " ", i));
  }
}

inline void ExpectPolygonsNear(const std::vector<scene::RawPolygon>& a,
                               const std::vector<scene::RawPolygon>& b, double tol,
                               const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].id, b[i].id) << what << " " << i;
    ExpectPointsNear(a[i].polygon, b[i].polygon, tol, absl::StrCat(what, " ", i));
  }
}

// Compares every field; `float_tol` applies to the per-state fields a format stores as float32
// (heading, velocity, box sizes), positions and map points must be equal.
inline void ExpectScenesNear(const scene::RawScene& a, const scene::RawScene& b, double float_tol) {
  ASSERT_EQ(a.dataset, b.dataset);
  ASSERT_EQ(a.scenario_id, b.scenario_id);
  ASSERT_EQ(a.map_name, b.map_name);
  ASSERT_EQ(a.timestamps_seconds, b.timestamps_seconds);
  ASSERT_EQ(a.current_step, b.current_step);
  ASSERT_EQ(a.ego_track_index, b.ego_track_index);
  ASSERT_EQ(a.focal_track_index, b.focal_track_index);
  ASSERT_EQ(a.tracks_to_predict.size(), b.tracks_to_predict.size());
  for (size_t i = 0; i < a.tracks_to_predict.size(); ++i) {
    ASSERT_EQ(a.tracks_to_predict[i].track_index, b.tracks_to_predict[i].track_index);
    ASSERT_EQ(a.tracks_to_predict[i].difficulty, b.tracks_to_predict[i].difficulty);
  }
  ASSERT_EQ(a.objects_of_interest, b.objects_of_interest);
  ASSERT_EQ(a.a2.start_timestamp_ns, b.a2.start_timestamp_ns);
  ASSERT_EQ(a.a2.end_timestamp_ns, b.a2.end_timestamp_ns);
  ASSERT_EQ(a.a2.map_id, b.a2.map_id);
  ASSERT_EQ(a.a2.slice_id, b.a2.slice_id);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t t = 0; t < a.tracks.size(); ++t) {
    const scene::RawTrack& ta = a.tracks[t];
    const scene::RawTrack& tb = b.tracks[t];
    ASSERT_EQ(ta.native_id, tb.native_id) << "track " << t;
    ASSERT_EQ(ta.numeric_id, tb.numeric_id) << "track " << t;
    ASSERT_EQ(ta.native_type, tb.native_type) << "track " << t;
    ASSERT_EQ(ta.type, tb.type) << "track " << t;
    ASSERT_EQ(ta.a2_category, tb.a2_category) << "track " << t;
    ASSERT_EQ(ta.states.size(), tb.states.size()) << "track " << t;
    for (size_t k = 0; k < ta.states.size(); ++k) {
      ExpectStateNear(ta.states[k], tb.states[k], float_tol,
                      absl::StrCat("track ", t, " step ", k));
    }
  }
  ASSERT_EQ(a.map.lanes.size(), b.map.lanes.size());
  for (size_t i = 0; i < a.map.lanes.size(); ++i) {
    ExpectLaneNear(a.map.lanes[i], b.map.lanes[i], 0.0, absl::StrCat("lane ", i));
  }
  ExpectPolygonsNear(a.map.crosswalks, b.map.crosswalks, 0.0, "crosswalk");
  ExpectPolygonsNear(a.map.drivable_areas, b.map.drivable_areas, 0.0, "drivable area");
  ExpectPolygonsNear(a.map.speed_bumps, b.map.speed_bumps, 0.0, "speed bump");
  ExpectPolygonsNear(a.map.driveways, b.map.driveways, 0.0, "driveway");
  ExpectPolylineFeaturesNear(a.map.road_edges, b.map.road_edges, 0.0, "road edge");
  ExpectPolylineFeaturesNear(a.map.road_lines, b.map.road_lines, 0.0, "road line");
  ASSERT_EQ(a.map.stop_signs.size(), b.map.stop_signs.size());
  for (size_t i = 0; i < a.map.stop_signs.size(); ++i) {
    ASSERT_EQ(a.map.stop_signs[i].id, b.map.stop_signs[i].id);
    ASSERT_EQ(a.map.stop_signs[i].lanes, b.map.stop_signs[i].lanes);
    ASSERT_EQ(a.map.stop_signs[i].position, b.map.stop_signs[i].position);
  }
  ASSERT_EQ(a.dynamic_map_states.size(), b.dynamic_map_states.size());
  for (size_t k = 0; k < a.dynamic_map_states.size(); ++k) {
    const auto& sa = a.dynamic_map_states[k].lane_states;
    const auto& sb = b.dynamic_map_states[k].lane_states;
    ASSERT_EQ(sa.size(), sb.size()) << "step " << k;
    for (size_t i = 0; i < sa.size(); ++i) {
      ASSERT_EQ(sa[i].lane, sb[i].lane);
      ASSERT_EQ(sa[i].state, sb[i].state);
      ASSERT_EQ(sa[i].stop_point, sb[i].stop_point);
    }
  }
}

// True when two oriented boxes (centre, heading, length, width) intersect (separating axes).
inline bool BoxesOverlap(const Eigen::Vector2d& ca, double ha, double la, double wa,
                         const Eigen::Vector2d& cb, double hb, double lb, double wb) {
  const std::array<Eigen::Vector2d, 4> axes = {
      Eigen::Vector2d(std::cos(ha), std::sin(ha)), Eigen::Vector2d(-std::sin(ha), std::cos(ha)),
      Eigen::Vector2d(std::cos(hb), std::sin(hb)), Eigen::Vector2d(-std::sin(hb), std::cos(hb))};
  const Eigen::Vector2d d = cb - ca;
  for (const Eigen::Vector2d& axis : axes) {
    const double ra = la / 2 * std::abs(axis.dot(axes[0])) + wa / 2 * std::abs(axis.dot(axes[1]));
    const double rb = lb / 2 * std::abs(axis.dot(axes[2])) + wb / 2 * std::abs(axis.dot(axes[3]));
    if (std::abs(axis.dot(d)) > ra + rb) return false;
  }
  return true;
}

// Distance from p to segment [a, b] in the plane, and whether the closest point is b itself
// with p beyond b.
inline double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b, bool* beyond_end) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? (p - a).dot(ab) / ab.squaredNorm() : 0.0;
  *beyond_end = t > 1.0;
  return (p - (a + std::clamp(t, 0.0, 1.0) * ab)).norm();
}

}  // namespace trajbench::synthetic::checks

#endif  // TRAJBENCH_TESTS_UNIT_SYNTHETIC_SCENE_CHECKS_H_
