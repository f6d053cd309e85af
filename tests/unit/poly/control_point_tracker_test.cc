#include "datasets/poly/control_point_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace trajbench::poly {
namespace {

// p(t) = p0 + v0 t + a t^2 / 2; by default a cyclist speeding up from 2 to 4 m/s while turning.
struct ConstantAcceleration {
  Eigen::Vector2d p0{12.0, -4.0};
  Eigen::Vector2d v0{2.0, 0.5};
  Eigen::Vector2d a{0.4, -0.2};
  Eigen::Vector2d Position(double t) const { return p0 + v0 * t + 0.5 * a * t * t; }
  Eigen::Vector2d Velocity(double t) const { return v0 + a * t; }
};

Eigen::Matrix4d Noise(double sigma_position, double sigma_velocity) {
  Eigen::Vector4d variances(sigma_position * sigma_position, sigma_position * sigma_position,
                            sigma_velocity * sigma_velocity, sigma_velocity * sigma_velocity);
  return variances.asDiagonal();
}

std::vector<TrackerObservation> Observe(const ConstantAcceleration& truth,
                                        const std::vector<double>& times, double sigma_position,
                                        double sigma_velocity, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<TrackerObservation> observations;
  for (double t : times) {
    TrackerObservation o;
    o.time = t;
    o.valid = true;
    o.position = truth.Position(t) + sigma_position * Eigen::Vector2d(unit(rng), unit(rng));
    o.velocity = truth.Velocity(t) + sigma_velocity * Eigen::Vector2d(unit(rng), unit(rng));
    // The filter is told a small floor even for exact data, as a real configuration would.
    o.covariance = Noise(std::max(sigma_position, 1e-3), std::max(sigma_velocity, 1e-2));
    observations.push_back(o);
  }
  return observations;
}

std::vector<double> RegularTimes(int count, double dt) {
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(i * dt);
  return times;
}

// Largest distance between the tracked curve and the truth at the valid observation times.
double MaxError(const BernsteinCurve& curve, const ConstantAcceleration& truth,
                const std::vector<TrackerObservation>& observations) {
  double worst = 0.0;
  for (const TrackerObservation& o : observations) {
    if (!o.valid) continue;
    worst = std::max(worst, (curve.Position(o.time) - truth.Position(o.time)).norm());
  }
  return worst;
}

TEST(ControlPointTrackerTest, NoiseFreeConstantAccelerationIsTrackedWithinOneCentimetre) {
  const ConstantAcceleration truth;
  const std::vector<TrackerObservation> observations =
      Observe(truth, RegularTimes(50, 0.1), 0.0, 0.0, 1);
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  EXPECT_EQ(tracked->updates, 50);
  EXPECT_NEAR(tracked->curve.s1(), 4.9, 1e-12);
  EXPECT_NEAR(tracked->curve.s0(), -0.1, 1e-12);
  EXPECT_LT(MaxError(tracked->curve, truth, observations), 0.01);
  // The velocity at the window end is the observed one.
  EXPECT_LT((tracked->curve.Velocity(4.9) - truth.Velocity(4.9)).norm(), 0.01);
}

TEST(ControlPointTrackerTest, FastVehicleShowsOnlyTheShrinkageOfTheTransitionPrior) {
  // A vehicle from 8 to 15 m/s covers about 55 m per window. Sigma_P = 2e5 shrinks the re-expressed
  // curve by a fraction of about 1e-3 per window, so the interior lags a few centimetres behind
  // the truth; with the prior switched off (Sigma_P -> infinity) and a longer track the error
  // vanishes, which shows that the lag is the prior's and not a modelling error.
  ConstantAcceleration truth;
  truth.v0 = {8.0, 1.5};
  truth.a = {1.2, -0.6};
  const std::vector<TrackerObservation> short_track =
      Observe(truth, RegularTimes(50, 0.1), 0.0, 0.0, 2);
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(short_track, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  EXPECT_LT(MaxError(tracked->curve, truth, short_track), 0.06);
  EXPECT_LT((tracked->curve.Position(4.9) - truth.Position(4.9)).norm(), 0.005);

  ControlPointTrackerOptions flat_prior;
  flat_prior.sigma_p = 1e12;
  const std::vector<TrackerObservation> long_track =
      Observe(truth, RegularTimes(150, 0.1), 0.0, 0.0, 2);
  tracked = TrackHistory(long_track, flat_prior);
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  const std::vector<TrackerObservation> last_window(long_track.end() - 50, long_track.end());
  EXPECT_LT(MaxError(tracked->curve, truth, last_window), 0.005);
}

TEST(ControlPointTrackerTest, NoisyTrackIsBetterThanTheObservations) {
  const ConstantAcceleration truth;
  const double sigma = 0.3;
  const std::vector<TrackerObservation> observations =
      Observe(truth, RegularTimes(50, 0.1), sigma, 0.5, 42);
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  double tracked_sq = 0.0;
  double raw_sq = 0.0;
  for (const TrackerObservation& o : observations) {
    tracked_sq += (tracked->curve.Position(o.time) - truth.Position(o.time)).squaredNorm();
    raw_sq += (o.position - truth.Position(o.time)).squaredNorm();
  }
  const double tracked_rms = std::sqrt(tracked_sq / observations.size());
  const double raw_rms = std::sqrt(raw_sq / observations.size());
  EXPECT_NEAR(raw_rms, sigma * std::sqrt(2.0), 0.25 * sigma);  // the noise really is there
  EXPECT_LT(tracked_rms, 0.75 * raw_rms);
}

TEST(ControlPointTrackerTest, SurvivesGapsAndIrregularSampling) {
  const ConstantAcceleration truth;
  std::vector<double> times;
  for (int i = 0; i < 50; ++i) times.push_back(0.1 * i + ((i % 3 == 0) ? 0.013 : -0.007));
  std::vector<TrackerObservation> observations = Observe(truth, times, 0.0, 0.0, 3);
  for (int i = 18; i < 30; ++i) observations[i].valid = false;  // 1.2 s without data
  observations[40].position.setConstant(std::nan(""));          // invalid steps may hold junk
  observations[40].valid = false;
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  EXPECT_EQ(tracked->updates, 37);
  EXPECT_LT(MaxError(tracked->curve, truth, observations), 0.01);
  EXPECT_TRUE(tracked->covariance.allFinite());
}

TEST(ControlPointTrackerTest, LateFirstObservationAndPositionOnly) {
  const ConstantAcceleration truth;
  std::vector<TrackerObservation> observations = Observe(truth, RegularTimes(50, 0.1), 0.0, 0.0, 4);
  for (int i = 0; i < 10; ++i) observations[i].valid = false;
  for (TrackerObservation& o : observations) o.has_velocity = false;
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  EXPECT_EQ(tracked->updates, 40);
  EXPECT_LT(MaxError(tracked->curve, truth, observations), 0.01);
}

TEST(ControlPointTrackerTest, GapLongerThanWindowRestartsTheTrack) {
  const ConstantAcceleration truth;
  std::vector<TrackerObservation> observations =
      Observe(truth, RegularTimes(100, 0.1), 0.0, 0.0, 5);
  for (int i = 10; i < 70; ++i) observations[i].valid = false;  // 6 s gap
  absl::StatusOr<TrackedHistory> tracked = TrackHistory(observations, {});
  ASSERT_TRUE(tracked.ok()) << tracked.status();
  std::vector<TrackerObservation> recent(observations.begin() + 70, observations.end());
  EXPECT_LT(MaxError(tracked->curve, truth, recent), 0.01);
}

TEST(ControlPointTrackerTest, RejectsBadInput) {
  const ConstantAcceleration truth;
  std::vector<TrackerObservation> observations = Observe(truth, RegularTimes(10, 0.1), 0.0, 0.0, 6);
  std::vector<TrackerObservation> none = observations;
  for (TrackerObservation& o : none) o.valid = false;
  EXPECT_FALSE(TrackHistory(none, {}).ok());
  EXPECT_FALSE(TrackHistory({}, {}).ok());
  std::vector<TrackerObservation> backwards = observations;
  backwards[5].time = backwards[4].time;
  const absl::Status status = TrackHistory(backwards, {}).status();
  EXPECT_NE(status.message().find("step 5"), std::string::npos) << status;
  std::vector<TrackerObservation> nan = observations;
  nan[3].velocity.x() = std::nan("");
  EXPECT_NE(TrackHistory(nan, {}).status().message().find("step 3"), std::string::npos);
  ControlPointTrackerOptions options;
  options.window = 0.0;
  EXPECT_FALSE(TrackHistory(observations, options).ok());
}

}  // namespace
}  // namespace trajbench::poly
