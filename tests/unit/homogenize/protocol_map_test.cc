#include "datasets/homogenize/protocol_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "datasets/poly/bernstein_curve.h"
#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::Line;
using builder::Points;
using ::testing::IsEmpty;
using ::testing::SizeIs;

scene::RawLane WaymoLane(int64_t id, scene::WoLaneType wo_type, scene::MapElementType type) {
  scene::RawLane lane;
  lane.id = id;
  lane.wo_type = wo_type;
  lane.type = type;
  lane.centerline = Line({0.0, 10.0 * id}, {30.0, 10.0 * id}, 16);
  return lane;
}

scene::RawMap WaymoMap() {
  scene::RawMap map;
  map.lanes.push_back(
      WaymoLane(1, scene::WoLaneType::kFreeway, scene::MapElementType::kVehicleLane));
  map.lanes.back().left_boundaries.push_back(
      {0, 15, 900, scene::WoRoadLineType::kSolidSingleWhite});
  map.lanes.push_back(
      WaymoLane(2, scene::WoLaneType::kSurfaceStreet, scene::MapElementType::kVehicleLane));
  map.lanes.back().right_boundaries.push_back({0, 7, 901, scene::WoRoadLineType::kUnknown});
  map.lanes.back().right_boundaries.push_back({7, 15, 902, scene::WoRoadLineType::kUnknown});
  map.lanes.push_back(WaymoLane(3, scene::WoLaneType::kBikeLane, scene::MapElementType::kBikeLane));
  map.lanes.push_back(WaymoLane(4, scene::WoLaneType::kUndefined, scene::MapElementType::kUnknown));
  map.crosswalks.push_back({50, Points({{0, 0}, {12, 0}, {12, 3}, {0, 3}})});
  map.road_lines.resize(3);
  map.stop_signs.resize(2);
  map.speed_bumps.resize(1);
  map.driveways.resize(4);
  map.road_edges.resize(5);
  return map;
}

TEST(ProtocolMapTest, WaymoKeepsLaneCentrelinesAndCrosswalksBothWays) {
  DecisionCounts decisions;
  const std::vector<scene::MapElement> map =
      ConvertProtocolMap(WaymoMap(), scene::DatasetId::kWaymo, {}, &decisions);
  ASSERT_THAT(map, SizeIs(5));
  EXPECT_EQ(map[0].id, 1);
  EXPECT_EQ(map[0].type, scene::MapElementType::kVehicleLane);
  EXPECT_EQ(map[1].id, 2);
  EXPECT_EQ(map[1].type, scene::MapElementType::kVehicleLane);
  EXPECT_EQ(map[2].id, 3);
  EXPECT_EQ(map[2].type, scene::MapElementType::kBikeLane);
  ASSERT_EQ(map[0].polyline.size(), 16);
  EXPECT_EQ(map[0].polyline.points()[15], Eigen::Vector2d(30, 10));
  // Crosswalk 50 (long edges along x at y = 0 and 3): (0, 1.5) -> (12, 1.5), then reversed.
  for (int i : {3, 4}) {
    EXPECT_EQ(map[i].id, 50);
    EXPECT_EQ(map[i].type, scene::MapElementType::kCrosswalk);
    ASSERT_EQ(map[i].polyline.size(), 2);
  }
  EXPECT_TRUE(map[3].polyline.points()[0].isApprox(Eigen::Vector2d(0, 1.5)));
  EXPECT_TRUE(map[3].polyline.points()[1].isApprox(Eigen::Vector2d(12, 1.5)));
  EXPECT_TRUE(map[4].polyline.points()[0].isApprox(Eigen::Vector2d(12, 1.5)));
  EXPECT_TRUE(map[4].polyline.points()[1].isApprox(Eigen::Vector2d(0, 1.5)));

  const DecisionCounts expected = {
      {"map.lane_type.TYPE_FREEWAY->vehicle_lane", 1},
      {"map.lane_type.TYPE_SURFACE_STREET->vehicle_lane", 1},
      {"map.lane_type.TYPE_BIKE_LANE->bike_lane", 1},
      {"map.lane.unknown_type_removed", 1},
      {"map.lane.boundaries_removed", 2},
      {"map.crosswalk.centre_line", 1},
      {"map.crosswalk.reversed_copy_added", 1},
      {"map.road_line.removed", 3},
      {"map.stop_sign.removed", 2},
      {"map.speed_bump.removed", 1},
      {"map.driveway.removed", 4},
  };
  EXPECT_EQ(decisions, expected);
}

TEST(ProtocolMapTest, CrosswalksOneWayWhenAsked) {
  DecisionCounts decisions;
  ProtocolMapOptions options;
  options.crosswalks_both_directions = false;
  const std::vector<scene::MapElement> map =
      ConvertProtocolMap(WaymoMap(), scene::DatasetId::kWaymo, options, &decisions);
  EXPECT_THAT(map, SizeIs(4));
  EXPECT_FALSE(decisions.contains("map.crosswalk.reversed_copy_added"));
}

TEST(ProtocolMapTest, ArgoverseLaneTypesAndRemovedLabels) {
  scene::RawMap map;
  const std::pair<scene::MapElementType, const char*> types[] = {
      {scene::MapElementType::kVehicleLane, "VEHICLE"},
      {scene::MapElementType::kBusLane, "BUS"},
      {scene::MapElementType::kBikeLane, "BIKE"}};
  for (const auto& [type, name] : types) {
    scene::RawLane& lane = map.lanes.emplace_back();
    lane.id = static_cast<int64_t>(map.lanes.size());
    lane.type = type;
    lane.centerline = Line({0, 0}, {10, 0}, 10);
    lane.left_boundary = Line({0, 1}, {10, 1}, 2);
    lane.right_boundary = Line({0, -1}, {10, -1}, 2);
  }
  map.lanes[1].is_intersection = true;
  map.lanes[2].centerline_source = scene::CenterlineSource::kDerivedFromBoundaries;
  map.lanes.emplace_back().type = scene::MapElementType::kVehicleLane;  // no centerline
  map.crosswalks.push_back({9, Points({{0, 0}, {2, 0}, {2, 10}, {0, 10}})});
  map.drivable_areas.resize(2);
  DecisionCounts decisions;
  const std::vector<scene::MapElement> elements =
      ConvertProtocolMap(map, scene::DatasetId::kArgoverse2, {}, &decisions);
  ASSERT_THAT(elements, SizeIs(5));
  EXPECT_EQ(elements[0].type, scene::MapElementType::kVehicleLane);
  EXPECT_EQ(elements[1].type, scene::MapElementType::kBusLane);
  EXPECT_EQ(elements[2].type, scene::MapElementType::kBikeLane);
  // A2 crosswalk: midpoints of the edge ends, (0, 5) -> (2, 5).
  EXPECT_TRUE(elements[3].polyline.points()[0].isApprox(Eigen::Vector2d(0, 5)));
  EXPECT_TRUE(elements[3].polyline.points()[1].isApprox(Eigen::Vector2d(2, 5)));
  const DecisionCounts expected = {
      {"map.lane_type.VEHICLE->vehicle_lane", 1},
      {"map.lane_type.BUS->bus_lane", 1},
      {"map.lane_type.BIKE->bike_lane", 1},
      {"map.lane.empty_removed", 1},
      {"map.lane.boundaries_removed", 3},
      {"map.lane.intersection_label_removed", 1},
      {"map.lane.centerline_derived_from_boundaries", 1},
      {"map.crosswalk.centre_line", 1},
      {"map.crosswalk.reversed_copy_added", 1},
  };
  EXPECT_EQ(decisions, expected);
}

TEST(ProtocolMapTest, PiecesCoverTheCentrelineByArcLength) {
  // A quarter circle of radius 20 m in 40 points (repeating the 10th point once).
  constexpr double kRadius = 20.0;
  std::vector<Eigen::Vector2d> xy;
  for (int i = 0; i < 40; ++i) {
    const double a = std::numbers::pi / 2 * i / 39.0;
    xy.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a));
    if (i == 10) xy.push_back(xy.back());
  }
  scene::RawMap map;
  scene::RawLane& lane = map.lanes.emplace_back();
  lane.type = scene::MapElementType::kVehicleLane;
  lane.centerline = Points(xy);
  DecisionCounts decisions;
  const std::vector<scene::MapElement> elements =
      ConvertProtocolMap(map, scene::DatasetId::kWaymo, {}, &decisions);
  ASSERT_THAT(elements, SizeIs(1));
  const scene::MapElement& element = elements[0];
  ASSERT_FALSE(element.pieces.empty());
  const double length = element.polyline.Length();
  EXPECT_DOUBLE_EQ(element.pieces.front().s0, 0.0);
  EXPECT_NEAR(element.pieces.back().s1, length, 1e-9);
  for (size_t p = 0; p < element.pieces.size(); ++p) {
    const scene::BernsteinPiece& piece = element.pieces[p];
    ASSERT_EQ(piece.control_points.rows(), scene::kMapPieceDegree + 1);
    if (p > 0) {
      EXPECT_NEAR(piece.s0, element.pieces[p - 1].s1, 1e-9);
    }
    const poly::BernsteinCurve curve(piece.control_points, piece.s0, piece.s1);
    // Inside a piece the curve's parameter is the fitted one, not the arc length: the curve is
    // checked to lie on the circle, and only its ends against the polyline at s0 and s1.
    for (int k = 0; k <= 10; ++k) {
      const double s = piece.s0 + (piece.s1 - piece.s0) * k / 10.0;
      EXPECT_NEAR(curve.Position(s).norm(), kRadius, 0.1) << "piece " << p << " s " << s;
    }
    for (double s : {piece.s0, piece.s1}) {
      EXPECT_LT((curve.Position(s) - element.polyline.Interpolate(s).value()).norm(), 0.1)
          << "piece " << p << " s " << s;
    }
  }
  EXPECT_FALSE(decisions.contains("map.pieces_not_fitted"));
}

TEST(ProtocolMapTest, WithoutFittingThereAreNoPieces) {
  DecisionCounts decisions;
  ProtocolMapOptions options;
  options.fit_pieces = false;
  for (const scene::MapElement& element :
       ConvertProtocolMap(WaymoMap(), scene::DatasetId::kWaymo, options, &decisions)) {
    EXPECT_THAT(element.pieces, IsEmpty());
  }
}

TEST(ProtocolMapTest, AnUnfittableLaneIsKeptWithoutPieces) {
  scene::RawMap map;
  scene::RawLane& lane = map.lanes.emplace_back();
  lane.type = scene::MapElementType::kVehicleLane;
  lane.centerline = Points({{3, 4}, {3, 4}});
  DecisionCounts decisions;
  const std::vector<scene::MapElement> elements =
      ConvertProtocolMap(map, scene::DatasetId::kWaymo, {}, &decisions);
  ASSERT_THAT(elements, SizeIs(1));
  EXPECT_THAT(elements[0].pieces, IsEmpty());
  EXPECT_EQ(decisions["map.pieces_not_fitted"], 1);
}

}  // namespace
}  // namespace trajbench::homogenize
