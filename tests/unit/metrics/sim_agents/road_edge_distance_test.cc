#include "server/metrics/sim_agents/road_edge_distance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace trajbench::metrics {
namespace {

Polyline3f Line(std::initializer_list<std::pair<float, float>> points, float z = 0.0f) {
  Polyline3f polyline;
  for (const auto& [x, y] : points) polyline.emplace_back(x, y, z);
  return polyline;
}

RoadEdgeIndex MakeIndex(const std::vector<Polyline3f>& edges, const FeatureOptions& options = {}) {
  absl::StatusOr<RoadEdgeIndex> index = RoadEdgeIndex::Create(edges, options);
  EXPECT_TRUE(index.ok()) << index.status();
  return *std::move(index);
}

// reference/waymo.md section 6 item 4: polyline (0,0) -> (0,2) points up; (-1, 1) is on its left
// (on the road) at 1 m, (2, 1) on its right at 2 m.
TEST(RoadEdgeDistanceTest, UpstreamSingleSegmentSides) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, 0}, {0, 2}})});
  EXPECT_NEAR(index.SignedDistance({-1, 1, 0}), -1.0f, 1e-6);
  EXPECT_NEAR(index.SignedDistance({2, 1, 0}), 2.0f, 1e-6);
}

// Upstream: x = 0 pointing down and x = 2 pointing up bound a road between them (both have the
// strip on their left): value |x - 1| - 1.
TEST(RoadEdgeDistanceTest, UpstreamTwoLinesBoundARoad) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, 10}, {0, -10}}), Line({{2, -10}, {2, 10}})});
  for (const float x : {-3.0f, -1.0f, 0.25f, 0.5f, 1.0f, 1.5f, 1.75f, 3.0f, 5.0f}) {
    EXPECT_NEAR(index.SignedDistance({x, 0.5f, 0}), std::fabs(x - 1.0f) - 1.0f, 1e-5) << "x " << x;
  }
}

// A closed counter-clockwise square (0,0) (10,0) (10,10) (0,10) (0,0): inside is on the left of
// every side (negative), outside positive. (5, 5): 5 m to all four sides; (5, -2): 2 m below
// the bottom; (12, -1): sqrt(5) from the corner (10, 0), outside.
TEST(RoadEdgeDistanceTest, CyclicSquareInsideAndOutside) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}})});
  EXPECT_NEAR(index.SignedDistance({5, 5, 0}), -5.0f, 1e-5);
  EXPECT_NEAR(index.SignedDistance({2, 3, 0}), -2.0f, 1e-5);
  EXPECT_NEAR(index.SignedDistance({5, -2, 0}), 2.0f, 1e-5);
  EXPECT_NEAR(index.SignedDistance({12, -1, 0}), std::sqrt(5.0f), 1e-5);
}

// A sharp left (convex) turn: A(-10, 0) -> V(0, 0) -> B(-10, 10). The point (2, 1) beyond the
// tip is sqrt(5) from V, a tie between the two segments; the first one wins the tie. Its own side
// sign is negative (1 m left of the x axis) but the corner is convex (cross((10, 0), (-10, 10)) =
// 100 > 0), so the larger of its sign and the next segment's (cross((2, 1), (-10, 10)) = 30 > 0)
// applies: off the road, +sqrt(5).
TEST(RoadEdgeDistanceTest, ConvexCornerTakesTheLargerSign) {
  const RoadEdgeIndex index = MakeIndex({Line({{-10, 0}, {0, 0}, {-10, 10}})});
  EXPECT_NEAR(index.SignedDistance({2, 1, 0}), std::sqrt(5.0f), 1e-5);
}

// The mirrored sharp right (concave) turn A(-10, 0) -> V(0, 0) -> B(-10, -10): at (2, -1) the first
// segment's own sign is positive but the corner is concave (cross = -100), so the smaller sign of
// the next segment (cross((2, -1), (-10, -10)) = -30) applies: on the road, -sqrt(5).
TEST(RoadEdgeDistanceTest, ConcaveCornerTakesTheSmallerSign) {
  const RoadEdgeIndex index = MakeIndex({Line({{-10, 0}, {0, 0}, {-10, -10}})});
  EXPECT_NEAR(index.SignedDistance({2, -1, 0}), -std::sqrt(5.0f), 1e-5);
}

// The closed triangle V(0,0) -> B(-10,10) -> A(-10,0) -> V (counter-clockwise, inside negative)
// has the same sharp convex corner at its start and end point V. At (1, -3) (outside, sqrt(10)
// from V) the first segment wins the tie with its start; its own sign is negative
// (cross((1, -3), (-10, 10)) = -20); wrapping to the last segment (cross((11, -3), (10, 0)) = 30)
// the convex rule gives +sqrt(10). Quirk 5: when a longer polyline exists the reference does not
// wrap and keeps the first segment's own sign, -sqrt(10), unless the option turns that off.
TEST(RoadEdgeDistanceTest, CyclicWrapAroundAndQuirk5) {
  const Polyline3f triangle = Line({{0, 0}, {-10, 10}, {-10, 0}, {0, 0}});
  const Polyline3f longer = Line({{100, 0}, {101, 0}, {102, 0}, {103, 0}, {104, 0}});
  const Eigen::Vector3f point(1, -3, 0);
  EXPECT_NEAR(MakeIndex({triangle}).SignedDistance(point), std::sqrt(10.0f), 1e-5);
  EXPECT_NEAR(MakeIndex({triangle, longer}).SignedDistance(point), -std::sqrt(10.0f), 1e-5);
  FeatureOptions every_cycle_wraps;
  every_cycle_wraps.road_edge_cyclic_longest_only = false;
  EXPECT_NEAR(MakeIndex({triangle, longer}, every_cycle_wraps).SignedDistance(point),
              std::sqrt(10.0f), 1e-5);
}

// The nearest segment is chosen with z counted three times: an edge 2 m away at the point's
// height (x = -2, pointing up, point on its right: +2) beats one 1 m away but 1.5 m higher
// (stretched sqrt(1 + 4.5^2) = 4.6 > 2, although its plain 3D distance 1.8 would be smaller).
TEST(RoadEdgeDistanceTest, HeightIsStretchedWhenChoosingTheSegment) {
  const RoadEdgeIndex index =
      MakeIndex({Line({{-2, -10}, {-2, 10}}, 0.0f), Line({{1, -10}, {1, 10}}, 1.5f)});
  EXPECT_NEAR(index.SignedDistance({0, 0, 0}), 2.0f, 1e-5);
}

// Box value = max over the 4 bottom corners: a 2 x 1 box at (-3, 1) next to x = 0 (pointing up,
// road on the left) has corners at x = -4 and -2 -> -2. Rotated by 90 deg its corners are at
// x = -3.5 and -2.5 -> -2.5.
TEST(RoadEdgeDistanceTest, BoxTakesTheWorstCorner) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, -10}, {0, 10}})});
  EXPECT_NEAR(index.BoxSignedDistance(-3, 1, 0.5f, 0, 2, 1, 1), -2.0f, 1e-5);
  EXPECT_NEAR(index.BoxSignedDistance(-3, 1, 0.5f, 1.5707963f, 2, 1, 1), -2.5f, 1e-5);
}

TEST(RoadEdgeDistanceTest, NoUsablePolylineIsAnError) {
  EXPECT_FALSE(RoadEdgeIndex::Create({}).ok());
  EXPECT_FALSE(RoadEdgeIndex::Create({Line({{1, 1}})}).ok());
}

// The tree search must find the exact nearest segment: on random flat polylines the magnitude
// equals a brute-force minimum of the point-to-segment distances, also for points far outside the
// map.
TEST(RoadEdgeDistanceTest, TreeSearchMatchesBruteForceDistance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coordinate(-200.0f, 200.0f), step(-15.0f, 15.0f);
  std::vector<Polyline3f> edges;
  for (int p = 0; p < 30; ++p) {
    Polyline3f polyline = {Eigen::Vector3f(coordinate(rng), coordinate(rng), 0)};
    for (int i = 0; i < 10; ++i) {
      polyline.push_back(polyline.back() + Eigen::Vector3f(step(rng), step(rng), 0));
    }
    edges.push_back(polyline);
  }
  const RoadEdgeIndex index = MakeIndex(edges);
  std::uniform_real_distribution<float> query(-600.0f, 600.0f);
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2f p(query(rng), query(rng));
    float best = INFINITY;
    for (const Polyline3f& polyline : edges) {
      for (size_t i = 0; i + 1 < polyline.size(); ++i) {
        const Eigen::Vector2f a = polyline[i].head<2>(), b = polyline[i + 1].head<2>();
        const float t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0f, 1.0f);
        best = std::min(best, (p - (a + t * (b - a))).norm());
      }
    }
    EXPECT_NEAR(std::fabs(index.SignedDistance({p.x(), p.y(), 0})), best, 1e-3)
        << "query " << p.transpose();
  }
}

// A box query searches the tree once for its four corners; it must equal the worst of the four
// single-point queries (corners (+-2, +-1) rotated by the heading, at the bottom z - 0.75).
TEST(RoadEdgeDistanceTest, BoxQueryEqualsItsCornerQueries) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> coordinate(-100.0f, 100.0f), step(-8.0f, 8.0f);
  std::vector<Polyline3f> edges;
  for (int p = 0; p < 20; ++p) {
    Polyline3f polyline = {Eigen::Vector3f(coordinate(rng), coordinate(rng), 0)};
    for (int i = 0; i < 12; ++i) {
      polyline.push_back(polyline.back() + Eigen::Vector3f(step(rng), step(rng), 0));
    }
    edges.push_back(polyline);
  }
  const RoadEdgeIndex index = MakeIndex(edges);
  std::uniform_real_distribution<float> query(-150.0f, 150.0f), angle(-3.14f, 3.14f);
  for (int q = 0; q < 500; ++q) {
    const float x = query(rng), y = query(rng), heading = angle(rng);
    const float c = std::cos(heading), s = std::sin(heading);
    float worst = -INFINITY;
    for (const float along : {2.0f, -2.0f}) {
      for (const float across : {1.0f, -1.0f}) {
        worst = std::max(worst, index.SignedDistance({c * along - s * across + x,
                                                      s * along + c * across + y, -0.75f}));
      }
    }
    EXPECT_EQ(index.BoxSignedDistance(x, y, 0.0f, heading, 4.0f, 2.0f, 1.5f), worst)
        << "box at " << x << ", " << y;
  }
}

TEST(RoadEdgeDistanceTest, NonFiniteQueryIsNan) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, 0}, {0, 2}})});
  EXPECT_TRUE(std::isnan(index.SignedDistance({NAN, 0, 0})));
}

// A finite query so far away that every squared distance overflows to inf still gets a segment
// (no read before the segment array) and a value that is not a finite distance.
TEST(RoadEdgeDistanceTest, QueryBeyondTheFloatRangeOfSquaresIsDefined) {
  const RoadEdgeIndex index = MakeIndex({Line({{0, 0}, {0, 2}}), Line({{5, 0}, {5, 2}})});
  const float value = index.SignedDistance({1e20f, 1e20f, 0});
  EXPECT_FALSE(std::isfinite(value) && std::abs(value) < 1e19f) << value;
  const float box = index.BoxSignedDistance(1e20f, -1e20f, 0, 0.3f, 4, 2, 1.5f);
  EXPECT_FALSE(std::isfinite(box) && std::abs(box) < 1e19f) << box;
}

}  // namespace
}  // namespace trajbench::metrics
