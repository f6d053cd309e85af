#include "datasets/homogenize/crosswalk_centre_line.h"

#include <gtest/gtest.h>

#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::Points;

void ExpectSegment(const std::optional<scene::Polyline>& line, const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b) {
  ASSERT_TRUE(line.has_value());
  ASSERT_EQ(line->size(), 2);
  EXPECT_TRUE(line->points()[0].isApprox(a, 1e-12)) << line->points()[0].transpose();
  EXPECT_TRUE(line->points()[1].isApprox(b, 1e-12)) << line->points()[1].transpose();
}

TEST(CrosswalkCentreLineTest, ArgoverseJoinsTheMidpointsOfTheEdgeEnds) {
  // edge1 = (0,0) -> (2,0), edge2 = (0,10) -> (2,10): polygon [e1[0], e1[1], e2[1], e2[0]]. The
  // edges are the short sides here; A2 takes them as given.
  const scene::RawPolygon crosswalk{7, Points({{0, 0}, {2, 0}, {2, 10}, {0, 10}})};
  ExpectSegment(CrosswalkCentreLine(crosswalk, scene::DatasetId::kArgoverse2), {0, 5}, {2, 5});
}

TEST(CrosswalkCentreLineTest, WaymoRunsBetweenTheLongEdges) {
  // Long edges p0p1 and p2p3 (12 m each), short ends 3 m.
  const scene::RawPolygon along_first{1, Points({{0, 0}, {12, 0}, {12, 3}, {0, 3}})};
  ExpectSegment(CrosswalkCentreLine(along_first, scene::DatasetId::kWaymo), {0, 1.5}, {12, 1.5});
  // The same rectangle starting at a short edge: long edges p1p2 and p3p0.
  const scene::RawPolygon along_second{2, Points({{0, 3}, {0, 0}, {12, 0}, {12, 3}})};
  ExpectSegment(CrosswalkCentreLine(along_second, scene::DatasetId::kWaymo), {0, 1.5}, {12, 1.5});
}

TEST(CrosswalkCentreLineTest, WaymoOutlinesOfOtherSizesUseThePrincipalAxis) {
  // A 10 x 2 rectangle with an extra vertex in the middle of its lower edge: the vertex mean is
  // (5, 0.8), the principal axis is x, and the vertices project onto [-5, 5] around it.
  const scene::RawPolygon pentagon{3, Points({{0, 0}, {5, 0}, {10, 0}, {10, 2}, {0, 2}})};
  ExpectSegment(CrosswalkCentreLine(pentagon, scene::DatasetId::kWaymo), {0, 0.8}, {10, 0.8});
}

TEST(CrosswalkCentreLineTest, DegenerateOutlinesHaveNone) {
  EXPECT_FALSE(CrosswalkCentreLine({1, Points({{0, 0}, {1, 0}})}, scene::DatasetId::kWaymo));
  EXPECT_FALSE(
      CrosswalkCentreLine({1, Points({{0, 0}, {1, 0}, {1, 1}})}, scene::DatasetId::kArgoverse2));
  EXPECT_FALSE(
      CrosswalkCentreLine({1, Points({{1, 1}, {1, 1}, {1, 1}, {1, 1}})}, scene::DatasetId::kWaymo));
}

}  // namespace
}  // namespace trajbench::homogenize
