#include "datasets/argoverse2/a2_map_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace trajbench::argoverse2 {
namespace {

using scene::CenterlineSource;
using scene::MapElementType;
using scene::MapPoints;
using scene::RawLane;
using scene::RawMap;
using scene::RawPolygon;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr char kSampleMap[] =
    "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151/"
    "log_map_archive_0a1e6f0a-1817-4a98-b02e-db8c9327d151.json";

// One lane without a stored centerline, one crossing, one area, in the av2 layout.
constexpr char kSmallMap[] = R"({
  "drivable_areas": {"7": {"area_boundary": [{"x": 0, "y": 0, "z": 1}, {"x": 4, "y": 0, "z": 1},
                                             {"x": 4, "y": 3, "z": 1}], "id": 7}},
  "lane_segments": {"123": {"id": 123, "is_intersection": true, "lane_type": "BUS",
      "left_lane_boundary": [{"x": 0, "y": 2, "z": 0}, {"x": 9, "y": 2, "z": 0}],
      "left_lane_mark_type": "SOLID_WHITE", "left_neighbor_id": null,
      "predecessors": [99, 100],
      "right_lane_boundary": [{"x": 0, "y": 0, "z": 0}, {"x": 9, "y": 0, "z": 0}],
      "right_lane_mark_type": "NONE", "right_neighbor_id": 555, "successors": []}},
  "pedestrian_crossings": {"9": {"edge1": [{"x": 0, "y": 0, "z": 0}, {"x": 0, "y": 5, "z": 0}],
      "edge2": [{"x": 3, "y": 0, "z": 0}, {"x": 3, "y": 5, "z": 0}], "id": 9}}
})";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

void ExpectSameLane(const RawLane& a, const RawLane& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.centerline, b.centerline) << a.id;
  EXPECT_EQ(a.centerline_source, b.centerline_source);
  EXPECT_EQ(a.left_boundary, b.left_boundary);
  EXPECT_EQ(a.right_boundary, b.right_boundary);
  EXPECT_EQ(a.left_mark_type, b.left_mark_type);
  EXPECT_EQ(a.right_mark_type, b.right_mark_type);
  EXPECT_EQ(a.is_intersection, b.is_intersection);
  EXPECT_EQ(a.predecessors, b.predecessors);
  EXPECT_EQ(a.successors, b.successors);
  ASSERT_EQ(a.left_neighbors.size(), b.left_neighbors.size());
  ASSERT_EQ(a.right_neighbors.size(), b.right_neighbors.size());
  for (size_t i = 0; i < a.left_neighbors.size(); ++i) {
    EXPECT_EQ(a.left_neighbors[i].feature_id, b.left_neighbors[i].feature_id);
  }
  for (size_t i = 0; i < a.right_neighbors.size(); ++i) {
    EXPECT_EQ(a.right_neighbors[i].feature_id, b.right_neighbors[i].feature_id);
  }
}

void ExpectSamePolygons(const std::vector<RawPolygon>& a, const std::vector<RawPolygon>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].polygon, b[i].polygon) << a[i].id;
  }
}

void ExpectSameMap(const RawMap& a, const RawMap& b) {
  ASSERT_EQ(a.lanes.size(), b.lanes.size());
  for (size_t i = 0; i < a.lanes.size(); ++i) ExpectSameLane(a.lanes[i], b.lanes[i]);
  ExpectSamePolygons(a.crosswalks, b.crosswalks);
  ExpectSamePolygons(a.drivable_areas, b.drivable_areas);
}

absl::Status ParseError(const std::string& json) { return ParseA2MapJson(json, "m.json").status(); }

TEST(ParseA2MapJsonTest, SmallMap) {
  absl::StatusOr<RawMap> map = ParseA2MapJson(kSmallMap, "small.json");
  ASSERT_TRUE(map.ok()) << map.status();
  ASSERT_EQ(map->lanes.size(), 1u);
  const RawLane& lane = map->lanes[0];
  EXPECT_EQ(lane.id, 123);
  EXPECT_EQ(lane.type, MapElementType::kBusLane);
  EXPECT_TRUE(lane.is_intersection);
  EXPECT_EQ(lane.left_mark_type, "SOLID_WHITE");
  EXPECT_EQ(lane.right_mark_type, "NONE");
  EXPECT_THAT(lane.predecessors, ElementsAre(99, 100));
  EXPECT_TRUE(lane.successors.empty());
  EXPECT_TRUE(lane.left_neighbors.empty());
  ASSERT_EQ(lane.right_neighbors.size(), 1u);
  EXPECT_EQ(lane.right_neighbors[0].feature_id, 555);
  EXPECT_EQ(lane.right_neighbors[0].self_start_index, -1);
  EXPECT_EQ(lane.right_neighbors[0].neighbor_end_index, -1);
  // No stored centerline: 10 points (k, 1, 0) midway between y = 2 and y = 0.
  EXPECT_EQ(lane.centerline_source, CenterlineSource::kDerivedFromBoundaries);
  ASSERT_EQ(lane.centerline.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR((lane.centerline[k] - Eigen::Vector3d(k, 1, 0)).norm(), 0.0, 1e-12) << k;
  }
  ASSERT_EQ(map->crosswalks.size(), 1u);
  EXPECT_EQ(map->crosswalks[0].id, 9);
  EXPECT_EQ(map->crosswalks[0].polygon, (MapPoints{{0, 0, 0}, {0, 5, 0}, {3, 5, 0}, {3, 0, 0}}));
  ASSERT_EQ(map->drivable_areas.size(), 1u);
  EXPECT_EQ(map->drivable_areas[0].id, 7);
  EXPECT_EQ(map->drivable_areas[0].polygon, (MapPoints{{0, 0, 1}, {4, 0, 1}, {4, 3, 1}}));
}

TEST(ParseA2MapJsonTest, ErrorsNameTheFieldPath) {
  const std::string wrong_type =
      Replace(kSmallMap, R"({"x": 9, "y": 2, "z": 0})", R"({"x": "9", "y": 2, "z": 0})");
  EXPECT_THAT(
      ParseError(wrong_type).message(),
      HasSubstr("m.json: lane_segments[\"123\"].left_lane_boundary[1].x: expected a number"));
  const std::string missing = Replace(kSmallMap, R"("lane_type": "BUS",)", "");
  EXPECT_THAT(ParseError(missing).message(),
              HasSubstr("lane_segments[\"123\"].lane_type: missing"));
  const std::string missing_z =
      Replace(kSmallMap, R"("x": 4, "y": 3, "z": 1)", R"("x": 4, "y": 3)");
  EXPECT_THAT(ParseError(missing_z).message(),
              HasSubstr("drivable_areas[\"7\"].area_boundary[2].z: missing"));
  const std::string bad_neighbor =
      Replace(kSmallMap, R"("right_neighbor_id": 555)", R"("right_neighbor_id": 5.5)");
  EXPECT_THAT(ParseError(bad_neighbor).message(),
              HasSubstr("lane_segments[\"123\"].right_neighbor_id: expected an integer"));
  const std::string bad_successor =
      Replace(kSmallMap, R"("successors": [])", R"("successors": [1, true])");
  EXPECT_THAT(ParseError(bad_successor).message(),
              HasSubstr("lane_segments[\"123\"].successors[1]: expected an integer"));
  const std::string bad_flag =
      Replace(kSmallMap, R"("is_intersection": true)", R"("is_intersection": 1)");
  EXPECT_THAT(ParseError(bad_flag).message(),
              HasSubstr("lane_segments[\"123\"].is_intersection: expected a boolean"));
  const std::string bad_lane_type = Replace(kSmallMap, R"("BUS")", R"("TRAM")");
  EXPECT_THAT(ParseError(bad_lane_type).message(),
              HasSubstr("lane_segments[\"123\"].lane_type: unknown lane type 'TRAM'"));
  const std::string bad_key = Replace(kSmallMap, R"("9": {)", R"("8": {)");
  EXPECT_THAT(ParseError(bad_key).message(),
              HasSubstr("pedestrian_crossings[\"8\"].id: id 9 differs from its key"));
  const std::string empty_edge =
      Replace(kSmallMap, R"("edge2": [{"x": 3, "y": 0, "z": 0}, {"x": 3, "y": 5, "z": 0}])",
              R"("edge2": [])");
  EXPECT_THAT(ParseError(empty_edge).message(),
              HasSubstr("pedestrian_crossings[\"9\"].edge2: expected at least one point"));
  const std::string no_section = Replace(kSmallMap, R"("pedestrian_crossings")", R"("crossings")");
  EXPECT_THAT(ParseError(no_section).message(), HasSubstr("m.json: pedestrian_crossings: missing"));
}

TEST(ParseA2MapJsonTest, RejectsMalformedJson) {
  EXPECT_THAT(ParseError("{\"drivable_areas\": {").message(), HasSubstr("m.json: not valid JSON"));
  EXPECT_THAT(ParseError("").message(), HasSubstr("not valid JSON"));
  EXPECT_THAT(ParseError("[1, 2]").message(), HasSubstr("expected a JSON object"));
  EXPECT_THAT(ParseError(R"({"drivable_areas": [], "lane_segments": {},
                             "pedestrian_crossings": {}})")
                  .message(),
              HasSubstr("drivable_areas: expected an object keyed by id"));
}

// Every proper prefix of a valid map is rejected with a message naming the source.
TEST(ParseA2MapJsonTest, EveryTruncationFails) {
  const std::string full = kSmallMap;
  for (size_t length = 0; length < full.size(); ++length) {
    const absl::StatusOr<RawMap> map = ParseA2MapJson(full.substr(0, length), "cut.json");
    ASSERT_FALSE(map.ok()) << length;
    EXPECT_THAT(map.status().message(), HasSubstr("cut.json: ")) << length;
  }
}

TEST(ParseA2MapJsonTest, SampleMapMatchesReference) {
  if (!std::filesystem::exists(kSampleMap)) GTEST_SKIP() << "sample A2 map absent: " << kSampleMap;
  absl::StatusOr<RawMap> map = ReadA2MapJson(kSampleMap);
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_EQ(map->drivable_areas.size(), 2u);
  EXPECT_EQ(map->lanes.size(), 71u);
  EXPECT_EQ(map->crosswalks.size(), 6u);
  // File order is kept: the first lane, area and crossing of the file.
  EXPECT_EQ(map->drivable_areas[0].id, 11055391);
  EXPECT_EQ(map->drivable_areas[1].id, 11055393);
  const RawLane& first = map->lanes[0];
  EXPECT_EQ(first.id, 205119120);
  EXPECT_EQ(first.type, MapElementType::kBikeLane);
  EXPECT_FALSE(first.is_intersection);
  EXPECT_EQ(first.left_mark_type, "DASHED_YELLOW");
  EXPECT_EQ(first.right_mark_type, "SOLID_WHITE");
  ASSERT_EQ(first.left_neighbors.size(), 1u);
  EXPECT_EQ(first.left_neighbors[0].feature_id, 205119290);
  EXPECT_TRUE(first.right_neighbors.empty());
  EXPECT_THAT(first.predecessors, ElementsAre(205119219));
  EXPECT_THAT(first.successors, ElementsAre(205119659));
  ASSERT_EQ(first.centerline.size(), 18u);
  EXPECT_EQ(first.centerline.front(), Eigen::Vector3d(-438.53, 1317.34, 0.0));
  EXPECT_EQ(first.left_boundary.size(), 3u);
  EXPECT_EQ(first.right_boundary.size(), 5u);
  EXPECT_EQ(first.right_boundary.back(), Eigen::Vector3d(-435.0, 1350.0, 22.87));
  const RawPolygon& crossing = map->crosswalks[0];
  EXPECT_EQ(crossing.id, 13294505);
  EXPECT_EQ(crossing.polygon, (MapPoints{{-435.15, 1475.88, 24.69},
                                         {-436.23, 1462.4, 24.47},
                                         {-432.61, 1462.08, 24.42},
                                         {-431.73, 1476.2, 24.73}}));
  // Stored centerlines (z = 0) end within mm of the boundary-endpoint midpoints: coordinates are
  // rounded to 1 cm, so the midpoint error is at most 0.005 sqrt(2) m.
  int bike = 0;
  for (const RawLane& lane : map->lanes) {
    EXPECT_EQ(lane.centerline_source, CenterlineSource::kStored) << lane.id;
    bike += lane.type == MapElementType::kBikeLane;
    for (const Eigen::Vector3d& point : lane.centerline) EXPECT_EQ(point.z(), 0.0) << lane.id;
    const Eigen::Vector2d start_mid =
        0.5 * (lane.left_boundary.front() + lane.right_boundary.front()).head<2>();
    const Eigen::Vector2d end_mid =
        0.5 * (lane.left_boundary.back() + lane.right_boundary.back()).head<2>();
    EXPECT_LT((lane.centerline.front().head<2>() - start_mid).norm(), 0.0075) << lane.id;
    EXPECT_LT((lane.centerline.back().head<2>() - end_mid).norm(), 0.0075) << lane.id;
  }
  EXPECT_EQ(bike, 37);
}

TEST(EncodeA2MapJsonTest, SampleMapRoundTrips) {
  if (!std::filesystem::exists(kSampleMap)) GTEST_SKIP() << "sample A2 map absent: " << kSampleMap;
  absl::StatusOr<RawMap> map = ReadA2MapJson(kSampleMap);
  ASSERT_TRUE(map.ok()) << map.status();
  EXPECT_TRUE(CheckA2MapEncodable(*map).ok()) << CheckA2MapEncodable(*map);
  absl::StatusOr<RawMap> again = ParseA2MapJson(EncodeA2MapJson(*map), "encoded");
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectSameMap(*again, *map);
}

TEST(EncodeA2MapJsonTest, HandBuiltMapRoundTrips) {
  RawMap map;
  RawLane stored;
  stored.id = 5;
  stored.type = MapElementType::kVehicleLane;
  stored.centerline = {{0.1, 0.2, 0.0}, {1.0 / 3.0, 2.5e-7, 0.0}};
  stored.left_boundary = {{0, 1, 2}};
  stored.right_boundary = {{0, -1, 2}, {1, -1, 2}};
  stored.left_mark_type = "DOUBLE_DASH_WHITE";
  stored.right_mark_type = "NONE";
  stored.successors = {6, 12345678901};
  stored.left_neighbors.resize(1);
  stored.left_neighbors[0].feature_id = 6;
  map.lanes.push_back(stored);
  absl::StatusOr<RawMap> small = ParseA2MapJson(kSmallMap, "small.json");
  ASSERT_TRUE(small.ok()) << small.status();
  map.lanes.push_back(small->lanes[0]);
  // A pentagon crossing splits into edges of 2 and 3 points and comes back unchanged.
  map.crosswalks.push_back(
      {.id = 3, .polygon = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}}});
  map.crosswalks.push_back(small->crosswalks[0]);
  map.drivable_areas = small->drivable_areas;
  ASSERT_TRUE(CheckA2MapEncodable(map).ok()) << CheckA2MapEncodable(map);
  absl::StatusOr<RawMap> again = ParseA2MapJson(EncodeA2MapJson(map), "encoded");
  ASSERT_TRUE(again.ok()) << again.status();
  ExpectSameMap(*again, map);
}

TEST(CheckA2MapEncodableTest, RejectsWhatA2CannotHold) {
  absl::StatusOr<RawMap> small = ParseA2MapJson(kSmallMap, "small.json");
  ASSERT_TRUE(small.ok()) << small.status();
  RawMap two_neighbors = *small;
  two_neighbors.lanes[0].right_neighbors.resize(2);
  EXPECT_THAT(CheckA2MapEncodable(two_neighbors).message(), HasSubstr("lane 123"));
  RawMap road_edge = *small;
  road_edge.road_edges.resize(1);
  EXPECT_FALSE(CheckA2MapEncodable(road_edge).ok());
  RawMap crosswalk_type = *small;
  crosswalk_type.lanes[0].type = MapElementType::kCrosswalk;
  EXPECT_THAT(CheckA2MapEncodable(crosswalk_type).message(), HasSubstr("not an A2 lane type"));
  RawMap moved = *small;
  moved.lanes[0].centerline[3].y() += 0.5;
  EXPECT_THAT(CheckA2MapEncodable(moved).message(), HasSubstr("derived centerline"));
  RawMap duplicate = *small;
  duplicate.crosswalks.push_back(duplicate.crosswalks[0]);
  EXPECT_THAT(CheckA2MapEncodable(duplicate).message(),
              HasSubstr("pedestrian_crossings: id 9 appears more than once"));
  RawMap not_finite = *small;
  not_finite.drivable_areas[0].polygon[1].x() = std::nan("");
  EXPECT_THAT(CheckA2MapEncodable(not_finite).message(), HasSubstr("drivable area 7"));
}

}  // namespace
}  // namespace trajbench::argoverse2
