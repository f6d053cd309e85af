#include "datasets/scene/oriented_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace trajbench::scene {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-12;

OrientedBox Box(double x, double y, double length, double width, double heading) {
  OrientedBox box;
  box.center = Eigen::Vector2d(x, y);
  box.length = length;
  box.width = width;
  box.heading = heading;
  return box;
}

void ExpectNear(const Eigen::Vector2d& actual, double x, double y) {
  EXPECT_NEAR(actual.x(), x, kTolerance);
  EXPECT_NEAR(actual.y(), y, kTolerance);
}

TEST(OrientedBoxTest, CornersOfAxisAlignedBox) {
  const auto corners = Box(1.0, 2.0, 4.0, 2.0, 0.0).Corners();
  ExpectNear(corners[0], 3.0, 1.0);   // front-right
  ExpectNear(corners[1], 3.0, 3.0);   // front-left
  ExpectNear(corners[2], -1.0, 3.0);  // rear-left
  ExpectNear(corners[3], -1.0, 1.0);  // rear-right
}

TEST(OrientedBoxTest, CornersOfBoxRotatedByNinetyDegrees) {
  // Length 4 now along +y, width 2 along x; the left side is -x.
  const auto corners = Box(0.0, 0.0, 4.0, 2.0, kPi / 2).Corners();
  ExpectNear(corners[0], 1.0, 2.0);
  ExpectNear(corners[1], -1.0, 2.0);
  ExpectNear(corners[2], -1.0, -2.0);
  ExpectNear(corners[3], 1.0, -2.0);
}

TEST(OrientedBoxTest, CornersAreCounterClockwise) {
  // Shoelace sum of the corners: positive (and equal to 2 x length x width) only for CCW order.
  const auto c = Box(-3.0, 5.0, 4.5, 1.8, 2.2).Corners();
  double twice_area = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = c[i];
    const Eigen::Vector2d& b = c[(i + 1) % 4];
    twice_area += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(twice_area, 2.0 * 4.5 * 1.8, 1e-9);
}

TEST(OrientedBoxTest, ContainsInRotatedBox) {
  const OrientedBox box = Box(0.0, 0.0, 4.0, 2.0, kPi / 2);
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(0.0, 1.9)));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(0.9, -1.9)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(1.9, 0.0)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(0.0, 2.1)));
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(1.0, 0.0)));  // on the boundary
}

TEST(OrientedBoxTest, ContainsInTranslatedBox) {
  const OrientedBox box = Box(10.0, -5.0, 2.0, 1.0, 0.0);
  EXPECT_TRUE(box.Contains(Eigen::Vector2d(10.9, -4.6)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_FALSE(box.Contains(Eigen::Vector2d(10.0, -4.4)));
}

// The four cases below are WO's distance-to-nearest-object expectations with rounding factor 0
// (reference/waymo.md section 6, item 2): touching boxes have distance 0.
TEST(OrientedBoxTest, TouchingAlongTheLength) {
  const OrientedBox a = Box(0.0, 0.0, 2.0, 1.0, 0.0);
  const OrientedBox b = Box(3.0, 0.0, 4.0, 1.0, 0.0);
  EXPECT_TRUE(BoxesOverlap(a, b));
  EXPECT_EQ(BoxDistance(a, b), 0.0);
}

TEST(OrientedBoxTest, TouchingAlongTheWidth) {
  const OrientedBox a = Box(0.0, 0.0, 1.0, 1.0, 0.0);
  const OrientedBox b = Box(0.0, 1.5, 1.0, 2.0, 0.0);
  EXPECT_TRUE(BoxesOverlap(a, b));
  EXPECT_EQ(BoxDistance(a, b), 0.0);
}

TEST(OrientedBoxTest, TouchingWithOneBoxRotated) {
  const OrientedBox a = Box(0.0, 0.0, 2.0, 1.0, kPi / 2);
  const OrientedBox b = Box(1.0, 0.0, 1.0, 1.0, 0.0);
  EXPECT_NEAR(BoxDistance(a, b), 0.0, kTolerance);
}

TEST(OrientedBoxTest, FacingBoxesTenMetresApart) {
  const OrientedBox a = Box(6.0, 0.0, 2.0, 1.0, kPi);
  const OrientedBox b = Box(-6.0, 0.0, 2.0, 1.0, 0.0);
  EXPECT_FALSE(BoxesOverlap(a, b));
  EXPECT_NEAR(BoxDistance(a, b), 10.0, 1e-9);
}

TEST(OrientedBoxTest, CornerToCornerContact) {
  // 2 x 2 at the origin and 6 x 4 at (4, 3) share the corner (1, 1).
  const OrientedBox a = Box(0.0, 0.0, 2.0, 2.0, 0.0);
  const OrientedBox b = Box(4.0, 3.0, 6.0, 4.0, 0.0);
  EXPECT_TRUE(BoxesOverlap(a, b));
  EXPECT_EQ(BoxDistance(a, b), 0.0);
}

TEST(OrientedBoxTest, DiagonallySeparatedSquares) {
  // Nearest corners (0.5, 0.5) and (2.5, 2.5).
  const OrientedBox a = Box(0.0, 0.0, 1.0, 1.0, 0.0);
  const OrientedBox b = Box(3.0, 3.0, 1.0, 1.0, 0.0);
  EXPECT_FALSE(BoxesOverlap(a, b));
  EXPECT_NEAR(BoxDistance(a, b), 2.0 * std::sqrt(2.0), kTolerance);
}

TEST(OrientedBoxTest, SeparatedAlongARotatedAxisThoughBoundingBoxesOverlap) {
  // a: 4 x 0.5 along the diagonal y = x; b: unit square at (1.5, -1.5). Their axis-aligned
  // bounding boxes overlap, but b's nearest corner (1, -1) lies sqrt(2) from the diagonal, i.e.
  // sqrt(2) - 0.25 from a's long side (and within its length).
  const OrientedBox a = Box(0.0, 0.0, 4.0, 0.5, kPi / 4);
  const OrientedBox b = Box(1.5, -1.5, 1.0, 1.0, 0.0);
  EXPECT_FALSE(BoxesOverlap(a, b));
  EXPECT_NEAR(BoxDistance(a, b), std::sqrt(2.0) - 0.25, kTolerance);
  EXPECT_NEAR(BoxDistance(b, a), std::sqrt(2.0) - 0.25, kTolerance);
}

TEST(OrientedBoxTest, CrossingBoxesOverlap) {
  // A plus sign: two 4 x 1 boxes crossing at the origin; no corner of either is inside the other.
  const OrientedBox a = Box(0.0, 0.0, 4.0, 1.0, 0.0);
  const OrientedBox b = Box(0.0, 0.0, 4.0, 1.0, kPi / 2);
  EXPECT_TRUE(BoxesOverlap(a, b));
  EXPECT_EQ(BoxDistance(a, b), 0.0);
}

TEST(OrientedBoxTest, BoxInsideAnotherOverlaps) {
  const OrientedBox outer = Box(0.0, 0.0, 10.0, 10.0, 0.3);
  const OrientedBox inner = Box(0.5, -0.5, 1.0, 1.0, 1.0);
  EXPECT_TRUE(BoxesOverlap(outer, inner));
  EXPECT_TRUE(BoxesOverlap(inner, outer));
  EXPECT_EQ(BoxDistance(inner, outer), 0.0);
}

}  // namespace
}  // namespace trajbench::scene
