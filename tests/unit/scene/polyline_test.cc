#include "datasets/scene/polyline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace trajbench::scene {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kTolerance = 1e-12;

void ExpectNear(const Eigen::Vector2d& actual, double x, double y) {
  EXPECT_NEAR(actual.x(), x, kTolerance);
  EXPECT_NEAR(actual.y(), y, kTolerance);
}

// (0, 0) -> (3, 0) -> (3, 4): lengths 3 and 4.
Polyline LShape() { return Polyline({{0.0, 0.0}, {3.0, 0.0}, {3.0, 4.0}}); }

TEST(PointToSegmentDistanceTest, BeforeTheStartAfterTheEndAndInTheMiddle) {
  const Eigen::Vector2d a(0.0, 0.0);
  const Eigen::Vector2d b(4.0, 0.0);
  EXPECT_NEAR(PointToSegmentDistance({-3.0, 4.0}, a, b), 5.0, kTolerance);  // 3-4-5 to a
  EXPECT_NEAR(PointToSegmentDistance({7.0, -4.0}, a, b), 5.0, kTolerance);  // 3-4-5 to b
  EXPECT_NEAR(PointToSegmentDistance({2.0, 3.0}, a, b), 3.0, kTolerance);   // perpendicular
  EXPECT_NEAR(PointToSegmentDistance({1.0, 0.0}, a, b), 0.0, kTolerance);   // on it
}

TEST(PointToSegmentDistanceTest, SlantedSegment) {
  // Segment along y = x; (0, 2) projects to (1, 1) at distance sqrt(2).
  EXPECT_NEAR(PointToSegmentDistance({0.0, 2.0}, {0.0, 0.0}, {2.0, 2.0}), std::sqrt(2.0),
              kTolerance);
}

TEST(PointToSegmentDistanceTest, DegenerateSegmentIsAPoint) {
  EXPECT_NEAR(PointToSegmentDistance({4.0, 5.0}, {1.0, 1.0}, {1.0, 1.0}), 5.0, kTolerance);
}

TEST(PolylineTest, ArcLengthOfLShape) {
  const Polyline line = LShape();
  EXPECT_EQ(line.size(), 3);
  EXPECT_THAT(line.cumulative_length(), ElementsAre(0.0, 3.0, 7.0));
  EXPECT_EQ(line.Length(), 7.0);
}

TEST(PolylineTest, LengthOfEmptyAndOnePointPolylines) {
  EXPECT_EQ(Polyline().Length(), 0.0);
  EXPECT_TRUE(Polyline().empty());
  EXPECT_EQ(Polyline({{2.0, 3.0}}).Length(), 0.0);
}

TEST(PolylineTest, InterpolateAtKnownArcLengths) {
  const Polyline line = LShape();
  ExpectNear(*line.Interpolate(0.0), 0.0, 0.0);
  ExpectNear(*line.Interpolate(1.5), 1.5, 0.0);
  ExpectNear(*line.Interpolate(3.0), 3.0, 0.0);
  ExpectNear(*line.Interpolate(5.0), 3.0, 2.0);
  ExpectNear(*line.Interpolate(7.0), 3.0, 4.0);
}

TEST(PolylineTest, InterpolateClampsOutsideTheLine) {
  const Polyline line = LShape();
  ExpectNear(*line.Interpolate(-1.0), 0.0, 0.0);
  ExpectNear(*line.Interpolate(10.0), 3.0, 4.0);
}

TEST(PolylineTest, InterpolateAcrossARepeatedPoint) {
  const Polyline line({{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}});
  EXPECT_EQ(line.Length(), 2.0);
  ExpectNear(*line.Interpolate(0.0), 0.0, 0.0);
  ExpectNear(*line.Interpolate(1.0), 1.0, 0.0);
}

TEST(PolylineTest, InterpolateErrors) {
  EXPECT_THAT(Polyline().Interpolate(0.0).status().message(), HasSubstr("empty polyline"));
  const absl::StatusOr<Eigen::Vector2d> nan = LShape().Interpolate(std::nan(""));
  EXPECT_EQ(nan.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(nan.status().message(), HasSubstr("not finite"));
}

TEST(PolylineTest, ProjectOntoFirstSegment) {
  const PolylineProjection p = *LShape().Project({1.0, 1.0});
  EXPECT_NEAR(p.distance, 1.0, kTolerance);
  EXPECT_EQ(p.segment, 0);
  EXPECT_NEAR(p.arc_length, 1.0, kTolerance);
  ExpectNear(p.point, 1.0, 0.0);
}

TEST(PolylineTest, ProjectOntoSecondSegment) {
  const PolylineProjection p = *LShape().Project({4.0, 2.0});
  EXPECT_NEAR(p.distance, 1.0, kTolerance);
  EXPECT_EQ(p.segment, 1);
  EXPECT_NEAR(p.arc_length, 5.0, kTolerance);
  ExpectNear(p.point, 3.0, 2.0);
}

TEST(PolylineTest, ProjectOntoTheCornerPicksTheLowerSegment) {
  // (5, -1) is nearest to the corner (3, 0), the end of segment 0 and start of segment 1.
  const PolylineProjection p = *LShape().Project({5.0, -1.0});
  EXPECT_NEAR(p.distance, std::sqrt(5.0), kTolerance);
  EXPECT_EQ(p.segment, 0);
  EXPECT_NEAR(p.arc_length, 3.0, kTolerance);
  ExpectNear(p.point, 3.0, 0.0);
}

TEST(PolylineTest, ProjectBeyondEitherEnd) {
  const PolylineProjection after = *LShape().Project({3.0, 7.0});
  EXPECT_NEAR(after.distance, 3.0, kTolerance);
  EXPECT_EQ(after.segment, 1);
  EXPECT_NEAR(after.arc_length, 7.0, kTolerance);
  const PolylineProjection before = *LShape().Project({-3.0, -4.0});
  EXPECT_NEAR(before.distance, 5.0, kTolerance);
  EXPECT_EQ(before.segment, 0);
  EXPECT_NEAR(before.arc_length, 0.0, kTolerance);
}

TEST(PolylineTest, ProjectOntoOnePointPolyline) {
  const PolylineProjection p = *Polyline({{1.0, 1.0}}).Project({4.0, 5.0});
  EXPECT_NEAR(p.distance, 5.0, kTolerance);
  EXPECT_EQ(p.segment, 0);
  EXPECT_EQ(p.arc_length, 0.0);
  ExpectNear(p.point, 1.0, 1.0);
}

TEST(PolylineTest, ProjectOntoEmptyPolylineFails) {
  EXPECT_EQ(Polyline().Project({0.0, 0.0}).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(PolylineTest, ResampleKeepsTheEndPoint) {
  // s = 0, 2, 4, 6 and the end at 7.
  const Polyline resampled = *LShape().Resample(2.0);
  ASSERT_EQ(resampled.size(), 5);
  ExpectNear(resampled.points()[0], 0.0, 0.0);
  ExpectNear(resampled.points()[1], 2.0, 0.0);
  ExpectNear(resampled.points()[2], 3.0, 1.0);
  ExpectNear(resampled.points()[3], 3.0, 3.0);
  ExpectNear(resampled.points()[4], 3.0, 4.0);
}

TEST(PolylineTest, ResampleAtAnExactDivisorAddsNoExtraPoint) {
  const Polyline resampled = *LShape().Resample(3.5);
  ASSERT_EQ(resampled.size(), 3);
  ExpectNear(resampled.points()[1], 3.0, 0.5);
  ExpectNear(resampled.points()[2], 3.0, 4.0);
}

TEST(PolylineTest, ResampleWithSpacingAboveTheLength) {
  const Polyline resampled = *LShape().Resample(10.0);
  ASSERT_EQ(resampled.size(), 2);
  ExpectNear(resampled.points()[0], 0.0, 0.0);
  ExpectNear(resampled.points()[1], 3.0, 4.0);
}

TEST(PolylineTest, ResampleOnePointPolyline) {
  const Polyline resampled = *Polyline({{2.0, -1.0}}).Resample(1.0);
  ASSERT_EQ(resampled.size(), 1);
  ExpectNear(resampled.points()[0], 2.0, -1.0);
}

TEST(PolylineTest, ResampleErrors) {
  const Polyline line = LShape();
  for (const double spacing : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const absl::StatusOr<Polyline> resampled = line.Resample(spacing);
    EXPECT_EQ(resampled.status().code(), absl::StatusCode::kInvalidArgument) << spacing;
    EXPECT_THAT(resampled.status().message(), HasSubstr("spacing")) << spacing;
  }
  // 7 m at 1 nm would be 7e9 points.
  EXPECT_THAT(line.Resample(1e-9).status().message(), HasSubstr("more than"));
  EXPECT_THAT(Polyline().Resample(1.0).status().message(), HasSubstr("empty polyline"));
}

TEST(PolylineTest, FromXyzDropsZ) {
  const std::vector<Eigen::Vector3d> points = {{1.0, 2.0, 30.0}, {4.0, 6.0, -9.0}};
  const Polyline line = PolylineFromXyz(points);
  ASSERT_EQ(line.size(), 2);
  ExpectNear(line.points()[1], 4.0, 6.0);
  EXPECT_NEAR(line.Length(), 5.0, kTolerance);  // the z difference does not count
}

TEST(PolygonTest, SignedAreaOfUnitSquareInBothOrientations) {
  const std::vector<Eigen::Vector2d> ccw = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const std::vector<Eigen::Vector2d> cw = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}};
  EXPECT_NEAR(SignedArea(ccw), 1.0, kTolerance);
  EXPECT_NEAR(SignedArea(cw), -1.0, kTolerance);
}

TEST(PolygonTest, SignedAreaOfThreeFourFiveTriangle) {
  const std::vector<Eigen::Vector2d> ccw = {{0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0}};
  const std::vector<Eigen::Vector2d> cw = {{0.0, 0.0}, {0.0, 3.0}, {4.0, 0.0}};
  EXPECT_NEAR(SignedArea(ccw), 6.0, kTolerance);
  EXPECT_NEAR(SignedArea(cw), -6.0, kTolerance);
}

TEST(PolygonTest, SignedAreaOfNonConvexPolygonAwayFromTheOrigin) {
  // A U shape: the 3 x 3 square at (10, 10) minus the 1 x 2 notch at x 11..12, y 11..13.
  const std::vector<Eigen::Vector2d> u = {{10.0, 10.0}, {13.0, 10.0}, {13.0, 13.0}, {12.0, 13.0},
                                          {12.0, 11.0}, {11.0, 11.0}, {11.0, 13.0}, {10.0, 13.0}};
  EXPECT_NEAR(SignedArea(u), 9.0 - 2.0, 1e-9);
}

TEST(PolygonTest, SignedAreaIgnoresARepeatedClosingVertexAndDegenerateInput) {
  const std::vector<Eigen::Vector2d> closed = {
      {0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}, {0.0, 0.0}};
  EXPECT_NEAR(SignedArea(closed), 4.0, kTolerance);
  const std::vector<Eigen::Vector2d> two = {{0.0, 0.0}, {2.0, 5.0}};
  EXPECT_EQ(SignedArea(two), 0.0);
}

TEST(PolygonTest, PointInUnitSquareInBothOrientations) {
  const std::vector<Eigen::Vector2d> ccw = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}};
  const std::vector<Eigen::Vector2d> cw = {{0.0, 0.0}, {0.0, 1.0}, {1.0, 1.0}, {1.0, 0.0}};
  for (const auto& square : {ccw, cw}) {
    EXPECT_TRUE(PointInPolygon({0.5, 0.5}, square));
    EXPECT_FALSE(PointInPolygon({1.5, 0.5}, square));
    EXPECT_FALSE(PointInPolygon({-0.5, 0.5}, square));
    EXPECT_FALSE(PointInPolygon({0.5, 1.5}, square));
    EXPECT_TRUE(PointInPolygon({1.0, 0.5}, square));  // on an edge
    EXPECT_TRUE(PointInPolygon({0.0, 0.0}, square));  // on a vertex
  }
}

TEST(PolygonTest, PointInNonConvexPolygon) {
  const std::vector<Eigen::Vector2d> u = {{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}, {2.0, 3.0},
                                          {2.0, 1.0}, {1.0, 1.0}, {1.0, 3.0}, {0.0, 3.0}};
  EXPECT_FALSE(PointInPolygon({1.5, 2.0}, u));  // in the notch
  EXPECT_TRUE(PointInPolygon({0.5, 2.0}, u));   // left arm
  EXPECT_TRUE(PointInPolygon({2.5, 2.0}, u));   // right arm
  EXPECT_TRUE(PointInPolygon({1.5, 0.5}, u));   // base
  // On the level of the notch floor: the ray to +x passes through the vertices (1, 1), (2, 1).
  EXPECT_TRUE(PointInPolygon({0.5, 1.0}, u));
  EXPECT_FALSE(PointInPolygon({-0.5, 1.0}, u));
  EXPECT_FALSE(PointInPolygon({3.5, 1.0}, u));
}

TEST(PolygonTest, PointInDegeneratePolygonIsFalse) {
  const std::vector<Eigen::Vector2d> two = {{0.0, 0.0}, {2.0, 0.0}};
  EXPECT_FALSE(PointInPolygon({1.0, 0.0}, two));
}

}  // namespace
}  // namespace trajbench::scene
