#include "datasets/poly/lane_fit.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace trajbench::poly {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

// count points evenly spread over an arc of the given radius and angle, centred at the origin.
MapElementPoints Arc(double radius, double angle, int count) {
  MapElementPoints points(count, 2);
  for (int l = 0; l < count; ++l) {
    const double a = angle * l / (count - 1);
    points.row(l) << radius * std::cos(a), radius * std::sin(a);
  }
  return points;
}

// Largest radial error of the classical cubic approximation of a circular arc of angle theta
// (end tangent lengths 4/3 tan(theta / 4) R): R (2 / 27) sin^6(theta / 4) / cos^2(theta / 4).
// For theta = 90 degrees this is the well-known 2.7e-4 R.
double ClassicalCubicArcError(double radius, double theta) {
  const double s = std::sin(theta / 4.0);
  const double c = std::cos(theta / 4.0);
  return radius * (2.0 / 27.0) * std::pow(s, 6) / (c * c);
}

TEST(LaneFitTest, HairpinIsSplitUntilEveryPieceFits) {
  // 270 degrees of a 20 m circle in 60 points.
  const double radius = 20.0;
  const double angle = 1.5 * kPi;
  const MapElementPoints points = Arc(radius, angle, 60);
  absl::StatusOr<TlsFitResult> whole = FitTotalLeastSquares(points);
  ASSERT_TRUE(whole.ok()) << whole.status();
  ASSERT_GE(whole->average_fit_error, 0.1);  // the premise: one cubic is not enough

  absl::StatusOr<std::vector<LanePiece>> pieces = FitLanePiecewise(points);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  // One split gives two arcs of about 135 degrees; a cubic exists whose every point is within
  // ClassicalCubicArcError (7 cm at 137 degrees) of each sample, so the least-squares optimum has
  // an AFE below that and below 0.1 m: no second split.
  ASSERT_EQ(pieces->size(), 2u);
  EXPECT_EQ(pieces->front().first_point, 0);
  EXPECT_EQ(pieces->back().last_point, 59);
  const double step = angle / 59.0;
  for (size_t i = 0; i < pieces->size(); ++i) {
    const LanePiece& piece = (*pieces)[i];
    const double piece_angle = step * (piece.last_point - piece.first_point);
    EXPECT_LT(piece.fit.average_fit_error, 0.1) << "piece " << i;
    EXPECT_LT(piece.fit.average_fit_error, ClassicalCubicArcError(radius, piece_angle))
        << "piece " << i;
    // Chord length of the input before the piece: 2 R sin(step / 2) per gap.
    EXPECT_NEAR(piece.start_length, piece.first_point * 2.0 * radius * std::sin(step / 2.0), 1e-9);
    // The curve starts and ends at (within fit accuracy) its end points.
    const Eigen::Vector2d first = points.row(piece.first_point).transpose();
    const Eigen::Vector2d last = points.row(piece.last_point).transpose();
    EXPECT_LT((piece.fit.curve.Position(piece.fit.curve.s0()) - first).norm(), 0.1);
    EXPECT_LT((piece.fit.curve.Position(piece.fit.curve.s1()) - last).norm(), 0.1);
    if (i + 1 < pieces->size()) {
      EXPECT_EQ(piece.last_point, (*pieces)[i + 1].first_point);
      const LanePiece& next = (*pieces)[i + 1];
      EXPECT_LT((piece.fit.curve.Position(piece.fit.curve.s1()) -
                 next.fit.curve.Position(next.fit.curve.s0()))
                    .norm(),
                0.1);
    }
  }
  EXPECT_EQ((*pieces)[0].last_point, 29);  // the middle of points 0..59
}

TEST(LaneFitTest, StraightLaneIsOnePiece) {
  MapElementPoints points(100, 2);
  for (int l = 0; l < 100; ++l) points.row(l) << 0.5 * l, -0.25 * l;
  absl::StatusOr<std::vector<LanePiece>> pieces = FitLanePiecewise(points);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  ASSERT_EQ(pieces->size(), 1u);
  EXPECT_EQ(pieces->front().first_point, 0);
  EXPECT_EQ(pieces->front().last_point, 99);
  EXPECT_LT(pieces->front().fit.average_fit_error, 1e-9);
}

TEST(LaneFitTest, DepthLimitsThePieces) {
  // A threshold no fit can meet splits as deep as allowed: 65 -> 33 -> 17 -> 9 points, all >= 8.
  const MapElementPoints points = Arc(10.0, kPi, 65);
  LaneFitOptions options;
  options.max_average_fit_error = 1e-300;
  for (int depth = 0; depth <= 3; ++depth) {
    options.max_depth = depth;
    absl::StatusOr<std::vector<LanePiece>> pieces = FitLanePiecewise(points, options);
    ASSERT_TRUE(pieces.ok()) << pieces.status();
    ASSERT_EQ(pieces->size(), size_t{1} << depth) << "depth " << depth;
    const int gaps = 64 >> depth;
    for (size_t i = 0; i < pieces->size(); ++i) {
      EXPECT_EQ((*pieces)[i].first_point, static_cast<int>(i) * gaps);
      EXPECT_EQ((*pieces)[i].last_point, static_cast<int>(i + 1) * gaps);
    }
  }
}

TEST(LaneFitTest, SmallPiecesAreNotSplit) {
  // 10 points split once into 5 and 6 points (sharing point 4); neither has 8.
  const MapElementPoints points = Arc(10.0, kPi, 10);
  LaneFitOptions options;
  options.max_average_fit_error = 1e-300;
  absl::StatusOr<std::vector<LanePiece>> pieces = FitLanePiecewise(points, options);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  ASSERT_EQ(pieces->size(), 2u);
  EXPECT_EQ((*pieces)[0].last_point, 4);
  EXPECT_EQ((*pieces)[1].first_point, 4);
  EXPECT_EQ((*pieces)[1].last_point, 9);

  options.min_points_to_split = 11;
  pieces = FitLanePiecewise(points, options);
  ASSERT_TRUE(pieces.ok()) << pieces.status();
  EXPECT_EQ(pieces->size(), 1u);
}

TEST(LaneFitTest, RejectsInvalidInput) {
  const MapElementPoints good = Arc(10.0, kPi, 12);
  const auto expect_error = [](const MapElementPoints& points, const LaneFitOptions& options,
                               const char* fragment) {
    absl::StatusOr<std::vector<LanePiece>> pieces = FitLanePiecewise(points, options);
    ASSERT_FALSE(pieces.ok()) << fragment;
    EXPECT_EQ(pieces.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(pieces.status().message(), HasSubstr(fragment));
  };
  LaneFitOptions options;
  options.max_average_fit_error = 0.0;
  expect_error(good, options, "max_average_fit_error");
  options.max_average_fit_error = std::numeric_limits<double>::quiet_NaN();
  expect_error(good, options, "max_average_fit_error");
  options = LaneFitOptions();
  options.min_points_to_split = 2;
  expect_error(good, options, "min_points_to_split");
  options = LaneFitOptions();
  options.max_depth = -1;
  expect_error(good, options, "max_depth");
  options = LaneFitOptions();
  options.tls.degree = 0;
  expect_error(good, options, "degree 0");

  expect_error(MapElementPoints(0, 2), LaneFitOptions(), "at least 2 points, got 0");
  MapElementPoints with_nan = good;
  with_nan(5, 0) = std::numeric_limits<double>::quiet_NaN();
  expect_error(with_nan, LaneFitOptions(), "point 5");

  // The second half (points 5..10) collapses onto one point: an error naming the piece.
  MapElementPoints collapsing(11, 2);
  for (int l = 0; l < 11; ++l) collapsing.row(l) << std::min(l, 5), (l < 5 ? 0.2 * l * l : 5.0);
  options = LaneFitOptions();
  options.max_average_fit_error = 1e-300;
  expect_error(collapsing, options, "piece [5, 10]");
}

}  // namespace
}  // namespace trajbench::poly
