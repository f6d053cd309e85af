#include "datasets/synthetic/path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace trajbench::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PathTest, StraightLineQueriesAndExtrapolation) {
  const Path path(Points2{{0, 0}, {3, 4}, {3, 4}, {6, 8}});
  EXPECT_DOUBLE_EQ(path.Length(), 10.0);
  EXPECT_EQ(path.points().size(), 3u);  // the repeated point is merged
  EXPECT_TRUE(path.PointAt(5.0).isApprox(Eigen::Vector2d(3, 4)));
  EXPECT_TRUE(path.PointAt(15.0).isApprox(Eigen::Vector2d(9, 12)));
  EXPECT_TRUE(path.PointAt(-5.0).isApprox(Eigen::Vector2d(-3, -4)));
  EXPECT_NEAR(path.HeadingAt(2.0), std::atan2(4.0, 3.0), 1e-12);
  EXPECT_NEAR(path.CurvatureAt(5.0), 0.0, 1e-12);
  // One metre to the left of (3, 4) heading along (0.6, 0.8) is (3 - 0.8, 4 + 0.6).
  EXPECT_TRUE(path.OffsetPointAt(5.0, 1.0).isApprox(Eigen::Vector2d(2.2, 4.6)));
}

TEST(PathTest, CircleHasCurvatureOneOverRadius) {
  const double radius = 20.0;
  Points2 points;
  for (int i = 0; i <= 400; ++i) {
    const double a = kPi * i / 400;
    points.push_back(radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  const Path path(points);
  EXPECT_NEAR(path.Length(), kPi * radius, 1e-3);
  EXPECT_NEAR(path.CurvatureAt(path.Length() / 2), 1.0 / radius, 1e-6);
  EXPECT_NEAR(path.Reversed().CurvatureAt(10.0), -1.0 / radius, 1e-6);
}

TEST(PathTest, SampleSpacingAndThen) {
  const Path path(Points2{{0, 0}, {10, 0}});
  const Points2 samples = path.Sample(1.0, 8.0, 1.5);
  ASSERT_EQ(samples.size(), 6u);  // ceil(7 / 1.5) = 5 intervals of 1.4 m
  EXPECT_TRUE(samples.front().isApprox(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(samples.back().isApprox(Eigen::Vector2d(8, 0)));
  const Path joined = path.Then(Path(Points2{{10, 0}, {10, 5}}));
  EXPECT_DOUBLE_EQ(joined.Length(), 15.0);
  EXPECT_EQ(joined.points().size(), 3u);
}

TEST(PathTest, DegeneratePathIsSafe) {
  const Path empty;
  EXPECT_EQ(empty.Length(), 0.0);
  EXPECT_TRUE(empty.PointAt(3.0).isZero());
  EXPECT_EQ(empty.HeadingAt(1.0), 0.0);
  const Path single(Points2{{1, 2}});
  EXPECT_TRUE(single.PointAt(3.0).isApprox(Eigen::Vector2d(1, 2)));
}

}  // namespace
}  // namespace trajbench::synthetic
