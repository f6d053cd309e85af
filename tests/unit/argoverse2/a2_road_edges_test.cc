#include "datasets/argoverse2/a2_road_edges.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "datasets/argoverse2/a2_map_json.h"

namespace trajbench::argoverse2 {
namespace {

using scene::Polyline;
using scene::RawPolygon;

constexpr char kSampleMap[] =
    "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151/"
    "log_map_archive_0a1e6f0a-1817-4a98-b02e-db8c9327d151.json";

// Axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise unless `clockwise`.
RawPolygon Rectangle(double x0, double y0, double x1, double y1, bool clockwise = false) {
  RawPolygon polygon;
  polygon.polygon = {{x0, y0, 7.0}, {x1, y0, 7.0}, {x1, y1, 7.0}, {x0, y1, 7.0}};
  if (clockwise) std::reverse(polygon.polygon.begin(), polygon.polygon.end());
  return polygon;
}

// The loop without its repeated last point, for SignedArea.
double LoopArea(const Polyline& loop) {
  const std::vector<Eigen::Vector2d>& points = loop.points();
  return scene::SignedArea(std::vector<Eigen::Vector2d>(points.begin(), points.end() - 1));
}

void ExpectClosed(const std::vector<Polyline>& loops) {
  for (const Polyline& loop : loops) {
    ASSERT_GE(loop.size(), 4);
    EXPECT_EQ(loop.points().front(), loop.points().back());
  }
}

std::vector<double> SortedLengths(const std::vector<Polyline>& loops) {
  std::vector<double> lengths;
  for (const Polyline& loop : loops) lengths.push_back(loop.Length());
  std::sort(lengths.begin(), lengths.end());
  return lengths;
}

TEST(RoadEdgesFromDrivableAreasTest, SquaresSharingAnEdgeGiveOneRectangle) {
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(0, 0, 1, 1), Rectangle(1, 0, 2, 1)});
  ASSERT_EQ(loops.size(), 1u);
  ExpectClosed(loops);
  EXPECT_NEAR(loops[0].Length(), 6.0, 1e-12);
  EXPECT_NEAR(LoopArea(loops[0]), 2.0, 1e-12);
  for (const Eigen::Vector2d& p : loops[0].points()) {
    EXPECT_TRUE(p.x() == 0 || p.x() == 1 || p.x() == 2) << p.transpose();
    EXPECT_TRUE(p.y() == 0 || p.y() == 1) << p.transpose();
  }
}

// A shared edge of different extent: [0,2]x[0,1] against [2,3]x[0.5,1.5] shares (2,0.5)-(2,1).
// Outline perimeter = 6 + 4 - 2 * 0.5 = 9, area 2 + 1 = 3.
TEST(RoadEdgesFromDrivableAreasTest, PartlySharedEdge) {
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(0, 0, 2, 1), Rectangle(2, 0.5, 3, 1.5, true)});
  ASSERT_EQ(loops.size(), 1u);
  ExpectClosed(loops);
  EXPECT_NEAR(loops[0].Length(), 9.0, 1e-12);
  EXPECT_NEAR(LoopArea(loops[0]), 3.0, 1e-12);
}

// [0,2]^2 and [1,3]^2: each loses two unit edges inside the other, 8 + 8 - 4 = 12; area 4 + 4 - 1.
TEST(RoadEdgesFromDrivableAreasTest, OverlappingSquares) {
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(0, 0, 2, 2), Rectangle(1, 1, 3, 3)});
  ASSERT_EQ(loops.size(), 1u);
  ExpectClosed(loops);
  EXPECT_NEAR(loops[0].Length(), 12.0, 1e-12);
  EXPECT_NEAR(LoopArea(loops[0]), 7.0, 1e-12);
}

// The diamond |x| + |y| <= 0.75 crosses every side of [-0.5, 0.5]^2 at |t| = 0.25: each side keeps
// 1 - 0.5, each tip adds two edges of 0.25 sqrt(2), so the perimeter is 2 + 2 sqrt(2); the area is
// 1 plus four triangles of base 0.5 and height 0.25.
TEST(RoadEdgesFromDrivableAreasTest, CrossingEdgesAtAnAngle) {
  RawPolygon diamond;
  diamond.polygon = {{0.75, 0, 0}, {0, 0.75, 0}, {-0.75, 0, 0}, {0, -0.75, 0}};
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(-0.5, -0.5, 0.5, 0.5), diamond});
  ASSERT_EQ(loops.size(), 1u);
  ExpectClosed(loops);
  EXPECT_NEAR(loops[0].Length(), 2 + 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(LoopArea(loops[0]), 1.0 + 4 * 0.0625, 1e-12);
  EXPECT_EQ(loops[0].size(), 17);
}

TEST(RoadEdgesFromDrivableAreasTest, DisjointSquaresGiveTwoLoops) {
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(0, 0, 1, 1), Rectangle(3, 0, 5, 2, true)});
  ASSERT_EQ(loops.size(), 2u);
  ExpectClosed(loops);
  EXPECT_EQ(SortedLengths(loops), (std::vector<double>{4.0, 8.0}));
  for (const Polyline& loop : loops) EXPECT_GT(LoopArea(loop), 0.0);
}

// Four rectangles around [1,2]^2: a 3 x 3 exterior (counter-clockwise, perimeter 12) and a unit
// hole (clockwise, perimeter 4).
TEST(RoadEdgesFromDrivableAreasTest, RingKeepsItsHole) {
  const std::vector<Polyline> loops = RoadEdgesFromDrivableAreas(
      {Rectangle(0, 0, 3, 1), Rectangle(0, 2, 3, 3), Rectangle(0, 1, 1, 2), Rectangle(2, 1, 3, 2)});
  ASSERT_EQ(loops.size(), 2u);
  ExpectClosed(loops);
  const Polyline& exterior = loops[0].Length() > loops[1].Length() ? loops[0] : loops[1];
  const Polyline& hole = loops[0].Length() > loops[1].Length() ? loops[1] : loops[0];
  EXPECT_NEAR(exterior.Length(), 12.0, 1e-12);
  EXPECT_NEAR(LoopArea(exterior), 9.0, 1e-12);
  EXPECT_NEAR(hole.Length(), 4.0, 1e-12);
  EXPECT_NEAR(LoopArea(hole), -1.0, 1e-12);
}

TEST(RoadEdgesFromDrivableAreasTest, ContainedAndDuplicatePolygonsVanish) {
  const std::vector<Polyline> loops = RoadEdgesFromDrivableAreas(
      {Rectangle(0, 0, 4, 4), Rectangle(1, 1, 2, 2), Rectangle(0, 0, 4, 4, true)});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_NEAR(loops[0].Length(), 16.0, 1e-12);
  EXPECT_NEAR(LoopArea(loops[0]), 16.0, 1e-12);
}

// Squares touching at one corner stay two loops (the leftmost turn at the shared vertex).
TEST(RoadEdgesFromDrivableAreasTest, CornerTouchGivesTwoLoops) {
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({Rectangle(0, 0, 1, 1), Rectangle(1, 1, 2, 2)});
  ASSERT_EQ(loops.size(), 2u);
  ExpectClosed(loops);
  EXPECT_EQ(SortedLengths(loops), (std::vector<double>{4.0, 4.0}));
}

TEST(RoadEdgesFromDrivableAreasTest, DegenerateInputIsIgnored) {
  RawPolygon two_points;
  two_points.polygon = {{0, 0, 0}, {1, 1, 0}};
  RawPolygon collinear;
  collinear.polygon = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  RawPolygon not_finite = Rectangle(0, 0, 1, 1);
  not_finite.polygon[2].x() = std::nan("");
  RawPolygon repeated = Rectangle(5, 5, 6, 6);
  repeated.polygon.push_back(repeated.polygon.front());
  repeated.polygon.insert(repeated.polygon.begin() + 1, repeated.polygon[1]);
  EXPECT_TRUE(RoadEdgesFromDrivableAreas({}).empty());
  const std::vector<Polyline> loops =
      RoadEdgesFromDrivableAreas({two_points, collinear, not_finite, RawPolygon(), repeated});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 5);
  EXPECT_NEAR(loops[0].Length(), 4.0, 1e-12);
}

TEST(RoadEdgesFromDrivableAreasTest, SampleMap) {
  if (!std::filesystem::exists(kSampleMap)) GTEST_SKIP() << "sample A2 map absent: " << kSampleMap;
  absl::StatusOr<scene::RawMap> map = ReadA2MapJson(kSampleMap);
  ASSERT_TRUE(map.ok()) << map.status();
  ASSERT_EQ(map->drivable_areas.size(), 2u);
  double perimeters = 0.0;
  double areas = 0.0;
  for (const RawPolygon& area : map->drivable_areas) {
    std::vector<Eigen::Vector2d> outline;
    for (const Eigen::Vector3d& p : area.polygon) outline.push_back(p.head<2>());
    outline.push_back(outline.front());
    perimeters += Polyline(outline).Length();
    outline.pop_back();
    areas += std::abs(scene::SignedArea(outline));
  }
  const std::vector<Polyline> loops = RoadEdgesFromDrivableAreas(map->drivable_areas);
  ASSERT_FALSE(loops.empty());
  ExpectClosed(loops);
  double length = 0.0;
  double union_area = 0.0;
  for (const Polyline& loop : loops) {
    length += loop.Length();
    union_area += LoopArea(loop);
  }
  EXPECT_LE(length, perimeters + 1e-6);
  EXPECT_GT(union_area, 0.0);
  EXPECT_LE(union_area, areas + 1e-6);
  // On a 0.5 m grid, away from the area outlines, a point is inside the union of the areas exactly
  // when an odd number of loops contains it (exterior minus holes).
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e18);
  Eigen::Vector2d high = Eigen::Vector2d::Constant(-1e18);
  for (const RawPolygon& area : map->drivable_areas) {
    outlines.emplace_back();
    for (const Eigen::Vector3d& p : area.polygon) {
      outlines.back().push_back(p.head<2>());
      low = low.cwiseMin(p.head<2>());
      high = high.cwiseMax(p.head<2>());
    }
  }
  int checked = 0;
  for (double x = low.x(); x <= high.x(); x += 0.5) {
    for (double y = low.y(); y <= high.y(); y += 0.5) {
      const Eigen::Vector2d point(x, y);
      bool near_outline = false;
      bool in_union = false;
      for (const std::vector<Eigen::Vector2d>& outline : outlines) {
        for (size_t i = 0; i < outline.size(); ++i) {
          near_outline |= scene::PointToSegmentDistance(point, outline[i],
                                                        outline[(i + 1) % outline.size()]) < 1e-3;
        }
        in_union |= scene::PointInPolygon(point, outline);
      }
      if (near_outline) continue;
      int containing = 0;
      for (const Polyline& loop : loops) containing += scene::PointInPolygon(point, loop.points());
      EXPECT_EQ(in_union, containing % 2 == 1) << point.transpose();
      ++checked;
    }
  }
  EXPECT_GT(checked, 10000);
  // Each area alone gives back its own outline.
  for (const RawPolygon& area : map->drivable_areas) {
    const std::vector<Polyline> own = RoadEdgesFromDrivableAreas({area});
    ASSERT_EQ(own.size(), 1u);
    std::vector<Eigen::Vector2d> outline;
    for (const Eigen::Vector3d& p : area.polygon) outline.push_back(p.head<2>());
    EXPECT_NEAR(std::abs(LoopArea(own[0])), std::abs(scene::SignedArea(outline)), 1e-6);
  }
}

}  // namespace
}  // namespace trajbench::argoverse2
