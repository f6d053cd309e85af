#include "datasets/poly/rts_smoother.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include "tests/unit/poly/rts_test_track.h"

namespace trajbench::poly {
namespace {

using ::testing::HasSubstr;

// Thesis table, A2 / WO non-ego: diag(0.01, 0.01, 1, 1) (variances).
const Eigen::Vector4d kNonEgoVariances(0.01, 0.01, 1.0, 1.0);

// Noise-free constant-acceleration motion p(t) = p0 + v0 t + a t^2 / 2 sampled at `times`.
Track ConstantAcceleration(const std::vector<double>& times, const Eigen::Vector2d& p0,
                           const Eigen::Vector2d& v0, const Eigen::Vector2d& a) {
  Track track;
  track.timestamps = times;
  for (double t : times) {
    track.positions.push_back(p0 + v0 * t + 0.5 * a * t * t);
    track.velocities.push_back(v0 + a * t);
  }
  return track;
}

std::vector<double> RegularTimes(int count, double dt) {
  std::vector<double> times;
  for (int i = 0; i < count; ++i) times.push_back(dt * i);
  return times;
}

// Independent reference: the posterior of the states of steps first..n-1 under the thesis model,
// from the normal equations of the whole track solved at once (the RTS smoother is the recursive
// solution of exactly this linear least-squares problem). Written from the model equations, not
// from the code under test; Q^-1 is the closed form of the inverse of the thesis' Q (checked by
// hand: Q Q^-1 = I entry by entry).
struct BatchPosterior {
  std::vector<RtsState> means;  // index 0 is step `first`
  std::vector<RtsCovariance> covariances;
};

using MatrixXld = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VectorXld = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// Solved in long double (64-bit mantissa) so that its own rounding, amplified by the condition
// number of the information matrix (~1e10: 720 / dt^5 against weakly observed accelerations), is
// ~1e-9 relative and far below the tolerances applied to the double-precision recursion.
BatchPosterior SolveBatch(const Track& track, std::size_t first, const Eigen::Vector4d& r,
                          double q) {
  const bool with_velocity = !track.velocities.empty();
  const int observed = with_velocity ? 4 : 2;
  const std::size_t n = track.timestamps.size();
  const int unknowns = static_cast<int>(6 * (n - first));
  MatrixXld information = MatrixXld::Zero(unknowns, unknowns);
  VectorXld moment = VectorXld::Zero(unknowns);
  const auto block = [](std::size_t k) { return static_cast<int>(6 * k); };

  // Prior at the first valid step: observed components from the observation with variance from
  // R, everything else 0 with variance 10.
  Eigen::Matrix<long double, 6, 1> prior_mean = Eigen::Matrix<long double, 6, 1>::Zero();
  Eigen::Matrix<long double, 6, 1> prior_variance =
      Eigen::Matrix<long double, 6, 1>::Constant(10.0L);
  prior_mean.head<2>() = track.positions[first].cast<long double>();
  prior_variance.head<2>() = r.head<2>().cast<long double>();
  if (with_velocity) {
    prior_mean.segment<2>(2) = track.velocities[first].cast<long double>();
    prior_variance.segment<2>(2) = r.tail<2>().cast<long double>();
  }
  for (int c = 0; c < 6; ++c) {
    information(c, c) += 1.0L / prior_variance(c);
    moment(c) += prior_mean(c) / prior_variance(c);
  }

  for (std::size_t k = first; k + 1 < n; ++k) {
    const long double dt = static_cast<long double>(track.timestamps[k + 1]) - track.timestamps[k];
    Eigen::Matrix<long double, 3, 3> f1;
    f1 << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
    Eigen::Matrix<long double, 3, 3> q_inverse1;
    q_inverse1 << 720 / std::pow(dt, 5), -360 / std::pow(dt, 4), 60 / std::pow(dt, 3),
        -360 / std::pow(dt, 4), 192 / std::pow(dt, 3), -36 / std::pow(dt, 2), 60 / std::pow(dt, 3),
        -36 / std::pow(dt, 2), 9 / dt;
    q_inverse1 /= q;
    Eigen::Matrix<long double, 6, 6> f = Eigen::Matrix<long double, 6, 6>::Zero();
    Eigen::Matrix<long double, 6, 6> q_inverse = Eigen::Matrix<long double, 6, 6>::Zero();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        for (int axis = 0; axis < 2; ++axis) {
          f(2 * i + axis, 2 * j + axis) = f1(i, j);
          q_inverse(2 * i + axis, 2 * j + axis) = q_inverse1(i, j);
        }
      }
    }
    // Residual x_{k+1} - F x_k = J [x_k; x_{k+1}] with J = [-F, I].
    Eigen::Matrix<long double, 6, 12> jacobian;
    jacobian << -f, Eigen::Matrix<long double, 6, 6>::Identity();
    information.block<12, 12>(block(k - first), block(k - first)) +=
        jacobian.transpose() * q_inverse * jacobian;
  }
  // The first observation is the prior (the thesis initialises the filtered x_1 from it), so
  // the measurements start after it.
  for (std::size_t k = first + 1; k < n; ++k) {
    if (!track.IsValid(k)) continue;
    for (int c = 0; c < observed; ++c) {
      const long double z = c < 2 ? track.positions[k](c) : track.velocities[k](c - 2);
      information(block(k - first) + c, block(k - first) + c) += 1.0L / r(c);
      moment(block(k - first) + c) += z / r(c);
    }
  }
  const Eigen::LLT<MatrixXld> factor(information);
  const VectorXld mean = factor.solve(moment);
  const MatrixXld covariance = factor.solve(MatrixXld::Identity(unknowns, unknowns));
  BatchPosterior posterior;
  for (std::size_t k = first; k < n; ++k) {
    posterior.means.push_back(mean.segment<6>(block(k - first)).cast<double>());
    posterior.covariances.push_back(
        covariance.block<6, 6>(block(k - first), block(k - first)).cast<double>());
  }
  return posterior;
}

double RmsPositionError(const std::vector<Eigen::Vector2d>& estimate,
                        const std::vector<Eigen::Vector2d>& truth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) sum += (estimate[i] - truth[i]).squaredNorm();
  return std::sqrt(sum / truth.size());
}

TEST(RtsObservationNoiseTest, IsTheThesisTableOfVariances) {
  for (scene::DatasetId dataset : {scene::DatasetId::kArgoverse2, scene::DatasetId::kWaymo}) {
    EXPECT_EQ(RtsObservationNoise(dataset, /*is_ego=*/true),
              Eigen::Vector4d(0.005, 0.005, 0.1, 0.1));
    EXPECT_EQ(RtsObservationNoise(dataset, /*is_ego=*/false), Eigen::Vector4d(0.01, 0.01, 1, 1));
  }
}

// With noise-free data the true trajectory has zero measurement and process residuals, so the
// only cost of the truth in the MAP objective J is the acceleration prior (mean 0, variance 10):
// J(truth) = |a|^2 / (2 * 10). The smoother minimises J, so J(smoothed) <= J(truth), and each
// measurement term |p_s - p|^2 / (2 R_p) alone is bounded by it:
// |p_s - p| <= |a| sqrt(R_p / 10) (5.4 cm here) and likewise |v_s - v| <= |a| sqrt(R_v / 10).
TEST(RtsSmootherTest, NoiseFreeConstantAccelerationStaysWithinTheMapBound) {
  const Eigen::Vector2d a(1.5, -0.8);
  const Track track = ConstantAcceleration(RegularTimes(51, 0.1), Eigen::Vector2d(1, -2),
                                           Eigen::Vector2d(3, 0.5), a);
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  ASSERT_EQ(smoothed->states.size(), 51u);
  EXPECT_EQ(smoothed->first_step, 0u);
  const double position_bound = a.norm() * std::sqrt(0.01 / 10.0);
  const double velocity_bound = a.norm() * std::sqrt(1.0 / 10.0);
  for (std::size_t k = 0; k < 51; ++k) {
    EXPECT_LE((smoothed->states[k].head<2>() - track.positions[k]).norm(), position_bound) << k;
    EXPECT_LE((smoothed->states[k].segment<2>(2) - track.velocities[k]).norm(), velocity_bound)
        << k;
  }
}

// In the limit R -> 0 the positions and velocities are pinned to the (exact) observations and
// only the accelerations e_k = a_s,k - a remain free. The process residual of step k is then
// w = (-e_k dt^2 / 2, -e_k dt, e_{k+1} - e_k), and with the closed-form Q^-1 (q = 1)
// w^T Q^-1 w = (9 e_k^2 - 6 e_k e_{k+1} + 9 e_{k+1}^2) / dt per axis. Minimising that plus the
// prior (a + e_0)^2 / 10 by hand: e_{k+1} - 6 e_k + e_{k-1} = 0 inside, so e_k = e_0 rho^k with
// rho = 3 - 2 sqrt(2); the first step gives e_0 = -a / (1 + 10 (9 - 3 rho) / dt).
// R is scaled by 1e-10; the neglected freedom of p and v changes e by a relative
// O(R_v * 192 / dt^3) = 2e-5, i.e. < 1e-7 m/s^2; the tolerance is 1e-3 of |e_0|.
TEST(RtsSmootherTest, VanishingObservationNoiseGivesTheAnalyticAccelerationBias) {
  const double dt = 0.1;
  const Eigen::Vector2d a(1.5, -0.8);
  const Track track = ConstantAcceleration(RegularTimes(51, dt), Eigen::Vector2d(1, -2),
                                           Eigen::Vector2d(3, 0.5), a);
  const Eigen::Vector4d r = 1e-10 * kNonEgoVariances;
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), r);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  const double rho = 3.0 - 2.0 * std::sqrt(2.0);
  const Eigen::Vector2d e0 = -a / (1.0 + 10.0 * (9.0 - 3.0 * rho) / dt);
  const double tolerance = 1e-3 * e0.norm();
  for (std::size_t k = 0; k < 51; ++k) {
    const Eigen::Vector2d expected = a + e0 * std::pow(rho, static_cast<double>(k));
    EXPECT_LE((smoothed->states[k].segment<2>(4) - expected).norm(), tolerance) << k;
    EXPECT_LE((smoothed->states[k].head<2>() - track.positions[k]).norm(),
              a.norm() * std::sqrt(r(0) / 10.0))
        << k;
    EXPECT_LE((smoothed->states[k].segment<2>(2) - track.velocities[k]).norm(),
              a.norm() * std::sqrt(r(2) / 10.0))
        << k;
  }
}

// Constant velocity is constant acceleration with a = 0, which matches the acceleration prior:
// the truth has J = 0, the minimum of a strictly convex J, so the smoother must return it
// exactly (up to rounding, 1e-9) at every estimated step, through gaps, irregular dt, leading
// and trailing invalid steps (whose stored values are garbage).
TEST(RtsSmootherTest, ConstantVelocityIsExactThroughGapsAndIrregularSteps) {
  const std::vector<double> times = {0.0,  0.07, 0.2,  0.31, 0.4,  0.55, 0.6,  0.73, 0.9,  1.0,
                                     1.12, 1.2,  1.33, 1.5,  1.58, 1.7,  1.81, 1.9,  2.05, 2.1};
  const Eigen::Vector2d p0(-4, 7);
  const Eigen::Vector2d v0(2.5, -1.25);
  Track track = ConstantAcceleration(times, p0, v0, Eigen::Vector2d::Zero());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k : {0u, 1u, 2u, 7u, 8u, 9u, 10u, 14u, 18u, 19u}) {
    track.MarkInvalid(k);
    track.positions[k] = Eigen::Vector2d(nan, 1e9);
    track.velocities[k] = Eigen::Vector2d(-1e9, nan);
  }
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  EXPECT_EQ(smoothed->first_step, 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(smoothed->states[k].array().isNaN().all()) << k;
    EXPECT_TRUE(smoothed->covariances[k].array().isNaN().all()) << k;
  }
  for (std::size_t k = 3; k < times.size(); ++k) {
    RtsState truth;
    truth << p0 + v0 * times[k], v0, 0.0, 0.0;
    EXPECT_LE((smoothed->states[k] - truth).cwiseAbs().maxCoeff(), 1e-9) << k;
  }
}

// A track with one valid step then invalid ones: the filter starts from that observation with the
// thesis' P_1 and nothing updates it, so the smoother returns the initial state and its
// prediction: p + v tau, v, a = 0; P_1 = diag(R_p, R_p, R_v, R_v, 10, 10); at the next step
// P = F P_1 F^T + Q, per axis entry (p, p) = R_p + R_v dt^2 + 10 dt^4 / 4 + dt^5 / 20.
TEST(RtsSmootherTest, SingleValidStepGivesTheInitialStateAndItsPrediction) {
  Track track;
  track.timestamps = {0.0, 0.5, 0.7};
  track.positions = {Eigen::Vector2d(9, 9), Eigen::Vector2d(1, 2), Eigen::Vector2d(0, 0)};
  track.velocities = {Eigen::Vector2d(0, 0), Eigen::Vector2d(3, -1), Eigen::Vector2d(0, 0)};
  track.MarkInvalid(0);
  track.MarkInvalid(2);
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  EXPECT_EQ(smoothed->first_step, 1u);
  RtsState initial;
  initial << 1, 2, 3, -1, 0, 0;
  EXPECT_LE((smoothed->states[1] - initial).cwiseAbs().maxCoeff(), 1e-12);
  RtsState predicted;
  predicted << 1 + 3 * 0.2, 2 - 1 * 0.2, 3, -1, 0, 0;
  EXPECT_LE((smoothed->states[2] - predicted).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Matrix<double, 6, 1> p1_diagonal =
      (Eigen::Matrix<double, 6, 1>() << 0.01, 0.01, 1, 1, 10, 10).finished();
  EXPECT_LE(
      (smoothed->covariances[1] - RtsCovariance(p1_diagonal.asDiagonal())).cwiseAbs().maxCoeff(),
      1e-12);
  const double dt = 0.2;
  const double expected_position_variance =
      0.01 + 1.0 * dt * dt + 10.0 * std::pow(dt, 4) / 4 + std::pow(dt, 5) / 20;
  EXPECT_NEAR(smoothed->covariances[2](0, 0), expected_position_variance, 1e-12);
  EXPECT_NEAR(smoothed->covariances[2](1, 1), expected_position_variance, 1e-12);
  EXPECT_NEAR(smoothed->covariances[2](4, 4), 10.0 + dt, 1e-12);  // acceleration: 10 + q dt
}

// Position only (A1 style): velocity starts at 0 with variance 10.
TEST(RtsSmootherTest, PositionOnlyStartsAtRestWithVelocityVarianceTen) {
  Track track;
  track.timestamps = {0.0};
  track.positions = {Eigen::Vector2d(5, -3)};
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  RtsState initial;
  initial << 5, -3, 0, 0, 0, 0;
  EXPECT_EQ(smoothed->states[0], initial);
  const Eigen::Matrix<double, 6, 1> p1_diagonal =
      (Eigen::Matrix<double, 6, 1>() << 0.01, 0.01, 10, 10, 10, 10).finished();
  EXPECT_EQ(smoothed->covariances[0], RtsCovariance(p1_diagonal.asDiagonal()));
}

// Noise drawn with the variances the smoother assumes (seeded). Its posterior variance of a
// position is at most R_p (it could always use that observation alone) and in fact much lower
// because neighbours and the velocity observations add information, so the RMS error must drop.
TEST(RtsSmootherTest, NoisyObservationsAreSmoothedTowardsTheTruth) {
  const Eigen::Vector2d a(0.8, 0.3);
  const Track truth =
      ConstantAcceleration(RegularTimes(51, 0.1), Eigen::Vector2d(0, 0), Eigen::Vector2d(8, 1), a);
  Track noisy =
      ConstantAcceleration(truth.timestamps, Eigen::Vector2d(0, 0), Eigen::Vector2d(8, 1), a);
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> position_noise(0.0, std::sqrt(kNonEgoVariances(0)));
  std::normal_distribution<double> velocity_noise(0.0, std::sqrt(kNonEgoVariances(2)));
  for (std::size_t k = 0; k < noisy.positions.size(); ++k) {
    noisy.positions[k] += Eigen::Vector2d(position_noise(rng), position_noise(rng));
    noisy.velocities[k] += Eigen::Vector2d(velocity_noise(rng), velocity_noise(rng));
  }
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(noisy.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  std::vector<Eigen::Vector2d> smoothed_positions;
  for (const RtsState& state : smoothed->states) smoothed_positions.push_back(state.head<2>());
  EXPECT_LT(RmsPositionError(smoothed_positions, truth.positions),
            RmsPositionError(noisy.positions, truth.positions));
}

// The recursion against the independent batch solution of the same model, on noisy data with
// irregular dt, a late first valid step, gaps and trailing invalid steps. They solve the same
// linear problem, so they differ only by the recursion's rounding: each step's 6 x 6 solve loses
// at most ~cond(P_pred) * eps ~ 1e7 * 1e-16 relative, accumulated over 40 steps on states of
// magnitude ~20: tolerance 1e-8 in the states and 1e-9 in the covariances.
void ExpectMatchesBatch(bool with_velocity) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(0.06, 0.14);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::vector<double> times = {0.0};
  for (int i = 1; i < 40; ++i) times.push_back(times.back() + jitter(rng));
  Track track = ConstantAcceleration(times, Eigen::Vector2d(2, 1), Eigen::Vector2d(4, -2),
                                     Eigen::Vector2d(-1, 0.5));
  for (Eigen::Vector2d& p : track.positions) p += Eigen::Vector2d(noise(rng), noise(rng));
  for (Eigen::Vector2d& v : track.velocities) v += Eigen::Vector2d(noise(rng), noise(rng));
  if (!with_velocity) track.velocities.clear();
  for (std::size_t k : {0u, 1u, 2u, 3u, 4u, 12u, 13u, 14u, 15u, 16u, 17u, 25u, 37u, 38u, 39u}) {
    track.MarkInvalid(k);
  }
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  ASSERT_EQ(smoothed->first_step, 5u);
  const BatchPosterior batch = SolveBatch(track, 5, kNonEgoVariances, 1.0);
  for (std::size_t k = 5; k < times.size(); ++k) {
    EXPECT_LE((smoothed->states[k] - batch.means[k - 5]).cwiseAbs().maxCoeff(), 1e-8) << k;
    EXPECT_LE((smoothed->covariances[k] - batch.covariances[k - 5]).cwiseAbs().maxCoeff(), 1e-9)
        << k;
  }
}

TEST(RtsSmootherTest, MatchesTheBatchPosteriorWithVelocity) { ExpectMatchesBatch(true); }

TEST(RtsSmootherTest, MatchesTheBatchPosteriorPositionOnly) { ExpectMatchesBatch(false); }

// The thesis' q = 1 is only a default: with q = 4 the recursion must match the q = 4 batch
// solution, and differ from the q = 1 one (so that the comparison can detect an ignored q).
TEST(RtsSmootherTest, HonoursTheProcessNoiseIntensity) {
  Track track = ConstantAcceleration(RegularTimes(20, 0.1), Eigen::Vector2d(0, 0),
                                     Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0));
  for (std::size_t k = 0; k < track.positions.size(); ++k) {
    track.positions[k].x() += (k % 2 == 0) ? 0.1 : -0.1;
  }
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances, 4.0);
  ASSERT_TRUE(smoothed.ok()) << smoothed.status();
  const BatchPosterior batch = SolveBatch(track, 0, kNonEgoVariances, 4.0);
  const BatchPosterior batch_q1 = SolveBatch(track, 0, kNonEgoVariances, 1.0);
  double largest_q_effect = 0.0;
  for (std::size_t k = 0; k < 20; ++k) {
    EXPECT_LE((smoothed->states[k] - batch.means[k]).cwiseAbs().maxCoeff(), 1e-8) << k;
    largest_q_effect =
        std::max(largest_q_effect, (batch_q1.means[k] - batch.means[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest_q_effect, 1e-3);
}

Track ThreeStepTrack() {
  Track track;
  track.timestamps = {0.0, 0.1, 0.2};
  track.positions = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0)};
  track.velocities = {Eigen::Vector2d(10, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(10, 0)};
  return track;
}

void ExpectInvalidArgument(const RtsObservations& observations, const std::string& what) {
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(observations, kNonEgoVariances);
  ASSERT_FALSE(smoothed.ok());
  EXPECT_EQ(smoothed.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(smoothed.status().message()), HasSubstr(what));
}

TEST(RtsSmootherTest, RejectsMismatchedLengths) {
  Track track = ThreeStepTrack();
  track.positions.pop_back();
  ExpectInvalidArgument(track.view(), "2 positions for 3 timestamps");
  track = ThreeStepTrack();
  track.velocities.pop_back();
  ExpectInvalidArgument(track.view(), "2 velocities for 3 timestamps");
  track = ThreeStepTrack();
  const bool flags[2] = {true, true};
  RtsObservations observations = track.view();
  observations.valid = flags;
  ExpectInvalidArgument(observations, "2 validity flags for 3 timestamps");
}

TEST(RtsSmootherTest, RejectsNonIncreasingTimestamps) {
  Track track = ThreeStepTrack();
  track.timestamps[2] = 0.1;
  ExpectInvalidArgument(track.view(), "step 2: timestamp");
  track.timestamps[2] = 0.05;
  ExpectInvalidArgument(track.view(), "step 2: timestamp");
}

TEST(RtsSmootherTest, RejectsNonFiniteValuesAtValidSteps) {
  Track track = ThreeStepTrack();
  track.timestamps[1] = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalidArgument(track.view(), "step 1: non-finite timestamp");
  track = ThreeStepTrack();
  track.positions[2].y() = std::numeric_limits<double>::infinity();
  ExpectInvalidArgument(track.view(), "step 2: non-finite position");
  track = ThreeStepTrack();
  track.velocities[1].x() = std::numeric_limits<double>::quiet_NaN();
  ExpectInvalidArgument(track.view(), "step 1: non-finite velocity");
  // The same value at an invalid step is ignored.
  track.MarkInvalid(1);
  EXPECT_TRUE(RtsSmooth(track.view(), kNonEgoVariances).ok());
}

TEST(RtsSmootherTest, RejectsTracksWithoutValidStep) {
  Track track = ThreeStepTrack();
  for (std::size_t k = 0; k < 3; ++k) track.MarkInvalid(k);
  ExpectInvalidArgument(track.view(), "no valid step among 3 steps");
  ExpectInvalidArgument(RtsObservations{}, "no valid step among 0 steps");
}

TEST(RtsSmootherTest, RejectsBadNoiseParameters) {
  const Track track = ThreeStepTrack();
  EXPECT_EQ(RtsSmooth(track.view(), Eigen::Vector4d(0.01, 0.0, 1, 1)).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RtsSmooth(track.view(), Eigen::Vector4d(0.01, 0.01, -1, 1)).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RtsSmooth(track.view(), Eigen::Vector4d(0.01, 0.01, 1, std::nan(""))).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(RtsSmooth(track.view(), kNonEgoVariances, -1.0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// dt^5 overflows double for a gap of 1e70 s: an error, not NaN states or a crash.
TEST(RtsSmootherTest, ReportsCovarianceOverflowForAnAbsurdGap) {
  Track track = ThreeStepTrack();
  track.timestamps[2] = 1e70;
  const absl::StatusOr<RtsSmoothedTrack> smoothed = RtsSmooth(track.view(), kNonEgoVariances);
  ASSERT_FALSE(smoothed.ok());
  EXPECT_EQ(smoothed.status().code(), absl::StatusCode::kOutOfRange);
  EXPECT_THAT(std::string(smoothed.status().message()), HasSubstr("step 2"));
}

}  // namespace
}  // namespace trajbench::poly
