#include "datasets/homogenize/history_curve.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "datasets/poly/bernstein_curve.h"
#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::AddVehicle;
using builder::MakeScene;
using ::testing::HasSubstr;

const StepWindow kWindow{50, 49, 41, 0.1};

TEST(HistoryCurveTest, RegularTimesAreAnExactGrid) {
  // Timestamps near 1.6e9 s carry rounding of about 2e-7 s, as A2's do.
  const scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2, 1.6e9);
  const std::vector<double> times = HistoryTimes(raw, kWindow);
  ASSERT_EQ(times.size(), 50u);
  EXPECT_EQ(times[49], 0.0);
  EXPECT_NEAR(times[0], -4.9, 1e-6);
  for (int k = 1; k < 50; ++k) EXPECT_EQ(times[k] - times[k - 1], times[49] - times[48]) << k;
  EXPECT_NEAR(times[49] - times[48], 0.1, 1e-6);
}

TEST(HistoryCurveTest, IrregularTimesAreTheTimestamps) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo, 0.0);
  raw.timestamps_seconds[10] += 0.004;
  const std::vector<double> times = HistoryTimes(raw, kWindow);
  ASSERT_EQ(times.size(), 50u);
  EXPECT_NEAR(times[10], 1.004 - 4.9, 1e-12);
  EXPECT_NEAR(times[11], 1.1 - 4.9, 1e-12);
  EXPECT_EQ(times[49], 0.0);
}

TEST(HistoryCurveTest, CurveEndsAtTheCurrentObservation) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  AddVehicle(&raw, 1, {0, 0}, {10, 0});
  const int other = AddVehicle(&raw, 2, {-20, 5}, {3, 4});
  raw.ego_track_index = 0;
  const absl::StatusOr<scene::BernsteinPiece> piece =
      FitHistoryCurve(raw, other, HistoryTimes(raw, kWindow));
  ASSERT_TRUE(piece.ok()) << piece.status();
  const poly::BernsteinCurve curve(piece->control_points, piece->s0, piece->s1);
  // Native step 49 of the track: (-20, 5) + 4.9 (3, 4); velocity (3, 4).
  EXPECT_LT((curve.Position(0.0) - Eigen::Vector2d(-20 + 14.7, 5 + 19.6)).norm(), 0.05);
  EXPECT_LT((curve.Velocity(0.0) - Eigen::Vector2d(3, 4)).norm(), 0.2);
  EXPECT_LT((curve.Position(-2.0) - Eigen::Vector2d(-20 + 8.7, 5 + 11.6)).norm(), 0.25);
}

TEST(HistoryCurveTest, TrackerErrorsNameTheScenarioAndTrack) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  const int track = AddVehicle(&raw, 1, {0, 0}, {10, 0});
  for (int k = 0; k < 50; ++k) builder::Invalidate(&raw, track, k);
  const absl::StatusOr<scene::BernsteinPiece> piece =
      FitHistoryCurve(raw, track, HistoryTimes(raw, kWindow));
  ASSERT_FALSE(piece.ok());
  EXPECT_THAT(piece.status().message(), HasSubstr("scenario 'wo-test' track 0 ('1')"));
}

}  // namespace
}  // namespace trajbench::homogenize
