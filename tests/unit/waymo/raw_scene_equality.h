// Test helper: ExpectRawScenesEqual(a, b) adds a GoogleTest failure for every field in which two
// RawScenes differ (exact comparison, doubles included), each naming the field, track and step.
#ifndef TRAJBENCH_TESTS_UNIT_WAYMO_RAW_SCENE_EQUALITY_H_
#define TRAJBENCH_TESTS_UNIT_WAYMO_RAW_SCENE_EQUALITY_H_

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::waymo {

inline void ExpectPointsEqual(const scene::MapPoints& a, const scene::MapPoints& b,
                              const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << where << " point " << i;
}

inline void ExpectBoundariesEqual(const std::vector<scene::RawBoundarySegment>& a,
                                  const std::vector<scene::RawBoundarySegment>& b,
                                  const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].lane_start_index, b[i].lane_start_index) << where << " " << i;
    EXPECT_EQ(a[i].lane_end_index, b[i].lane_end_index) << where << " " << i;
    EXPECT_EQ(a[i].boundary_feature_id, b[i].boundary_feature_id) << where << " " << i;
    EXPECT_EQ(a[i].boundary_type, b[i].boundary_type) << where << " " << i;
  }
}

inline void ExpectNeighborsEqual(const std::vector<scene::RawLaneNeighbor>& a,
                                 const std::vector<scene::RawLaneNeighbor>& b,
                                 const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].feature_id, b[i].feature_id) << where << " " << i;
    EXPECT_EQ(a[i].self_start_index, b[i].self_start_index) << where << " " << i;
    EXPECT_EQ(a[i].self_end_index, b[i].self_end_index) << where << " " << i;
    EXPECT_EQ(a[i].neighbor_start_index, b[i].neighbor_start_index) << where << " " << i;
    EXPECT_EQ(a[i].neighbor_end_index, b[i].neighbor_end_index) << where << " " << i;
    ExpectBoundariesEqual(a[i].boundaries, b[i].boundaries,
                          absl::StrCat(where, " ", i, " boundaries"));
  }
}

inline void ExpectLanesEqual(const scene::RawLane& a, const scene::RawLane& b,
                             const std::string& where) {
  EXPECT_EQ(a.id, b.id) << where;
  EXPECT_EQ(a.type, b.type) << where;
  EXPECT_EQ(a.wo_type, b.wo_type) << where;
  ExpectPointsEqual(a.centerline, b.centerline, where + " centerline");
  EXPECT_EQ(a.centerline_source, b.centerline_source) << where;
  ExpectPointsEqual(a.left_boundary, b.left_boundary, where + " left_boundary");
  ExpectPointsEqual(a.right_boundary, b.right_boundary, where + " right_boundary");
  EXPECT_EQ(a.left_mark_type, b.left_mark_type) << where;
  EXPECT_EQ(a.right_mark_type, b.right_mark_type) << where;
  ExpectBoundariesEqual(a.left_boundaries, b.left_boundaries, where + " left_boundaries");
  ExpectBoundariesEqual(a.right_boundaries, b.right_boundaries, where + " right_boundaries");
  EXPECT_EQ(a.speed_limit, b.speed_limit) << where;
  EXPECT_EQ(a.interpolating, b.interpolating) << where;
  EXPECT_EQ(a.is_intersection, b.is_intersection) << where;
  EXPECT_EQ(a.predecessors, b.predecessors) << where;
  EXPECT_EQ(a.successors, b.successors) << where;
  ExpectNeighborsEqual(a.left_neighbors, b.left_neighbors, where + " left_neighbors");
  ExpectNeighborsEqual(a.right_neighbors, b.right_neighbors, where + " right_neighbors");
}

inline void ExpectPolygonsEqual(const std::vector<scene::RawPolygon>& a,
                                const std::vector<scene::RawPolygon>& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id) << where << " " << i;
    ExpectPointsEqual(a[i].polygon, b[i].polygon, absl::StrCat(where, " ", i));
  }
}

inline void ExpectMapsEqual(const scene::RawMap& a, const scene::RawMap& b) {
  ASSERT_EQ(a.lanes.size(), b.lanes.size());
  for (size_t i = 0; i < a.lanes.size(); ++i) {
    ExpectLanesEqual(a.lanes[i], b.lanes[i], absl::StrCat("lane ", i));
  }
  ASSERT_EQ(a.road_lines.size(), b.road_lines.size());
  for (size_t i = 0; i < a.road_lines.size(); ++i) {
    EXPECT_EQ(a.road_lines[i].id, b.road_lines[i].id) << "road line " << i;
    EXPECT_EQ(a.road_lines[i].type, b.road_lines[i].type) << "road line " << i;
    ExpectPointsEqual(a.road_lines[i].polyline, b.road_lines[i].polyline,
                      absl::StrCat("road line ", i));
  }
  ASSERT_EQ(a.road_edges.size(), b.road_edges.size());
  for (size_t i = 0; i < a.road_edges.size(); ++i) {
    EXPECT_EQ(a.road_edges[i].id, b.road_edges[i].id) << "road edge " << i;
    EXPECT_EQ(a.road_edges[i].type, b.road_edges[i].type) << "road edge " << i;
    ExpectPointsEqual(a.road_edges[i].polyline, b.road_edges[i].polyline,
                      absl::StrCat("road edge ", i));
  }
  ASSERT_EQ(a.stop_signs.size(), b.stop_signs.size());
  for (size_t i = 0; i < a.stop_signs.size(); ++i) {
    EXPECT_EQ(a.stop_signs[i].id, b.stop_signs[i].id) << "stop sign " << i;
    EXPECT_EQ(a.stop_signs[i].position, b.stop_signs[i].position) << "stop sign " << i;
    EXPECT_EQ(a.stop_signs[i].lanes, b.stop_signs[i].lanes) << "stop sign " << i;
  }
  ExpectPolygonsEqual(a.crosswalks, b.crosswalks, "crosswalk");
  ExpectPolygonsEqual(a.drivable_areas, b.drivable_areas, "drivable area");
  ExpectPolygonsEqual(a.speed_bumps, b.speed_bumps, "speed bump");
  ExpectPolygonsEqual(a.driveways, b.driveways, "driveway");
}

inline void ExpectTracksEqual(const scene::RawTrack& a, const scene::RawTrack& b,
                              const std::string& where) {
  EXPECT_EQ(a.native_id, b.native_id) << where;
  EXPECT_EQ(a.numeric_id, b.numeric_id) << where;
  EXPECT_EQ(a.native_type, b.native_type) << where;
  EXPECT_EQ(a.type, b.type) << where;
  EXPECT_EQ(a.a2_category, b.a2_category) << where;
  ASSERT_EQ(a.states.size(), b.states.size()) << where;
  for (size_t t = 0; t < a.states.size(); ++t) {
    const scene::RawState& s = a.states[t];
    const scene::RawState& r = b.states[t];
    const std::string at = absl::StrCat(where, " step ", t);
    EXPECT_EQ(s.valid, r.valid) << at;
    EXPECT_EQ(s.x, r.x) << at;
    EXPECT_EQ(s.y, r.y) << at;
    EXPECT_EQ(s.z, r.z) << at;
    EXPECT_EQ(s.heading, r.heading) << at;
    EXPECT_EQ(s.vx, r.vx) << at;
    EXPECT_EQ(s.vy, r.vy) << at;
    EXPECT_EQ(s.length, r.length) << at;
    EXPECT_EQ(s.width, r.width) << at;
    EXPECT_EQ(s.height, r.height) << at;
  }
}

inline void ExpectRawScenesEqual(const scene::RawScene& a, const scene::RawScene& b) {
  EXPECT_EQ(a.dataset, b.dataset);
  EXPECT_EQ(a.scenario_id, b.scenario_id);
  EXPECT_EQ(a.map_name, b.map_name);
  EXPECT_EQ(a.timestamps_seconds, b.timestamps_seconds);
  EXPECT_EQ(a.current_step, b.current_step);
  ASSERT_EQ(a.tracks.size(), b.tracks.size());
  for (size_t i = 0; i < a.tracks.size(); ++i) {
    ExpectTracksEqual(a.tracks[i], b.tracks[i], absl::StrCat("track ", i));
  }
  EXPECT_EQ(a.ego_track_index, b.ego_track_index);
  EXPECT_EQ(a.focal_track_index, b.focal_track_index);
  ASSERT_EQ(a.tracks_to_predict.size(), b.tracks_to_predict.size());
  for (size_t i = 0; i < a.tracks_to_predict.size(); ++i) {
    EXPECT_EQ(a.tracks_to_predict[i].track_index, b.tracks_to_predict[i].track_index) << i;
    EXPECT_EQ(a.tracks_to_predict[i].difficulty, b.tracks_to_predict[i].difficulty) << i;
  }
  EXPECT_EQ(a.objects_of_interest, b.objects_of_interest);
  ExpectMapsEqual(a.map, b.map);
  ASSERT_EQ(a.dynamic_map_states.size(), b.dynamic_map_states.size());
  for (size_t t = 0; t < a.dynamic_map_states.size(); ++t) {
    const auto& sa = a.dynamic_map_states[t].lane_states;
    const auto& sb = b.dynamic_map_states[t].lane_states;
    ASSERT_EQ(sa.size(), sb.size()) << "dynamic map state " << t;
    for (size_t i = 0; i < sa.size(); ++i) {
      EXPECT_EQ(sa[i].lane, sb[i].lane) << "dynamic map state " << t << " lane " << i;
      EXPECT_EQ(sa[i].state, sb[i].state) << "dynamic map state " << t << " lane " << i;
      EXPECT_EQ(sa[i].stop_point, sb[i].stop_point) << "dynamic map state " << t << " " << i;
    }
  }
  EXPECT_EQ(a.a2.start_timestamp_ns, b.a2.start_timestamp_ns);
  EXPECT_EQ(a.a2.end_timestamp_ns, b.a2.end_timestamp_ns);
  EXPECT_EQ(a.a2.map_id, b.a2.map_id);
  EXPECT_EQ(a.a2.slice_id, b.a2.slice_id);
}

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_TESTS_UNIT_WAYMO_RAW_SCENE_EQUALITY_H_
