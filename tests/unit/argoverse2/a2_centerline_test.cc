#include "datasets/argoverse2/a2_centerline.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace trajbench::argoverse2 {
namespace {

using scene::MapPoints;
using ::testing::HasSubstr;

void ExpectNear(const MapPoints& actual, const MapPoints& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR((actual[i] - expected[i]).norm(), 0.0, 1e-12)
        << "point " << i << ": " << actual[i].transpose() << " vs " << expected[i].transpose();
  }
}

// An L of length 3 + 6 = 9 resampled to 10 points: one point per metre, the corner included.
TEST(ResampleByArcLengthTest, EquallySpacedAlongCorner) {
  const MapPoints corner = {{0, 0, 0}, {3, 0, 0}, {3, 6, 0}};
  absl::StatusOr<MapPoints> resampled = ResampleByArcLength(corner, 10);
  ASSERT_TRUE(resampled.ok()) << resampled.status();
  ExpectNear(*resampled, {{0, 0, 0},
                          {1, 0, 0},
                          {2, 0, 0},
                          {3, 0, 0},
                          {3, 1, 0},
                          {3, 2, 0},
                          {3, 3, 0},
                          {3, 4, 0},
                          {3, 5, 0},
                          {3, 6, 0}});
}

// Arc length is 3-D: a segment rising by 4 over 3 m has length 5.
TEST(ResampleByArcLengthTest, UsesThreeDimensionalLength) {
  const MapPoints ramp = {{0, 0, 0}, {3, 0, 4}, {3, 0, 9}};
  absl::StatusOr<MapPoints> resampled = ResampleByArcLength(ramp, 3);
  ASSERT_TRUE(resampled.ok()) << resampled.status();
  ExpectNear(*resampled, {{0, 0, 0}, {3, 0, 4}, {3, 0, 9}});
}

TEST(ResampleByArcLengthTest, ZeroLengthRepeatsThePoint) {
  absl::StatusOr<MapPoints> resampled = ResampleByArcLength({{1, 2, 3}, {1, 2, 3}}, 4);
  ASSERT_TRUE(resampled.ok()) << resampled.status();
  ExpectNear(*resampled, {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}});
}

TEST(ResampleByArcLengthTest, RejectsEmptyAndTooFewPoints) {
  EXPECT_FALSE(ResampleByArcLength({}, 10).ok());
  EXPECT_FALSE(ResampleByArcLength({{0, 0, 0}, {1, 0, 0}}, 1).ok());
}

TEST(A2CenterlineFromBoundariesTest, SinglePointBoundaryIsAveragedWithEveryPoint) {
  const MapPoints single = {{0, 2, 0}};
  const MapPoints other = {{0, 0, 0}, {4, 0, 2}, {8, 0, 0}};
  const MapPoints expected = {{0, 1, 0}, {2, 1, 1}, {4, 1, 0}};
  absl::StatusOr<MapPoints> left_single = A2CenterlineFromBoundaries(single, other);
  ASSERT_TRUE(left_single.ok()) << left_single.status();
  ExpectNear(*left_single, expected);
  absl::StatusOr<MapPoints> right_single = A2CenterlineFromBoundaries(other, single);
  ASSERT_TRUE(right_single.ok()) << right_single.status();
  ExpectNear(*right_single, expected);
}

// Left y = 1 and right y = -1, both 9 m long but with different vertices: the midline is 10 points
// (k, 0, 0), k = 0 .. 9.
TEST(A2CenterlineFromBoundariesTest, ResamplesBothToTenPointsAndAverages) {
  const MapPoints left = {{0, 1, 0}, {9, 1, 0}};
  const MapPoints right = {{0, -1, 0}, {2.5, -1, 0}, {3, -1, 0}, {9, -1, 0}};
  absl::StatusOr<MapPoints> mid = A2CenterlineFromBoundaries(left, right);
  ASSERT_TRUE(mid.ok()) << mid.status();
  MapPoints expected;
  for (int k = 0; k < 10; ++k) expected.push_back({static_cast<double>(k), 0, 0});
  ExpectNear(*mid, expected);
}

// Boundaries of different lengths are each resampled by their own arc length: left 0..9, right
// 0..18 gives x = 1.5 k.
TEST(A2CenterlineFromBoundariesTest, EachBoundaryUsesItsOwnLength) {
  absl::StatusOr<MapPoints> mid =
      A2CenterlineFromBoundaries({{0, 2, 0}, {9, 2, 0}}, {{0, 0, 0}, {18, 0, 0}});
  ASSERT_TRUE(mid.ok()) << mid.status();
  ASSERT_EQ(mid->size(), 10u);
  for (int k = 0; k < 10; ++k) {
    EXPECT_NEAR((*mid)[k].x(), 1.5 * k, 1e-12);
    EXPECT_NEAR((*mid)[k].y(), 1.0, 1e-12);
  }
}

TEST(A2CenterlineFromBoundariesTest, RejectsEmptyBoundary) {
  absl::StatusOr<MapPoints> mid = A2CenterlineFromBoundaries({}, {{0, 0, 0}});
  ASSERT_FALSE(mid.ok());
  EXPECT_THAT(mid.status().message(), HasSubstr("left"));
}

}  // namespace
}  // namespace trajbench::argoverse2
