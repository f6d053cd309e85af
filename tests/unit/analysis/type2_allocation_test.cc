// Type2Model::LogLikelihood allocates nothing once its workspace is warm: every heap allocation of
// the process is counted (malloc is interposed here and forwards to glibc's allocator, which also
// serves Eigen) while a model evaluates trajectories it has seen the length of.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <vector>

#include "datasets/analysis/trajectory_sampler.h"
#include "datasets/analysis/type2_likelihood.h"
#include "datasets/analysis/type2_parameters.h"

namespace {
std::atomic<long> allocations{0};
}  // namespace

// A sanitizer owns malloc and free: interposing malloc there would hand its free foreign blocks.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;

extern "C" void* __libc_malloc(std::size_t size);  // glibc

extern "C" void* malloc(std::size_t size) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace trajbench::analysis {
namespace {

void ExpectNoAllocation(NoiseModelKind kind) {
  if (kSanitized) GTEST_SKIP() << "malloc is the sanitizer's in this build; count not taken";
  const int degree = 5;
  TrajectorySamplerOptions options;
  options.degree = degree;
  options.prior_covariance_axis_order = Eigen::MatrixXd::Identity(2 * degree, 2 * degree);
  options.kind = kind;
  options.ego = {0.05, 0.0};
  options.polar = {2e-3, 1e-3, 2e-4, 2e-5, 0.04};
  options.steps = 51;
  std::vector<PreparedTrajectory> prepared;
  for (const AnalysisTrajectory& trajectory : SampleTrajectories(options, 8)) {
    prepared.push_back(*PrepareTrajectory(trajectory, degree, kind));
  }
  Type2Model model(EncodeType2Parameters(degree, kind, options.prior_covariance_axis_order,
                                         options.ego, options.polar));
  model.LogLikelihood(prepared.front(), true);  // sizes the per-sample buffers
  const long before = allocations.load();
  double total = 0.0;
  for (const PreparedTrajectory& trajectory : prepared) {
    total += model.LogLikelihood(trajectory, true);
    total += model.LogLikelihood(trajectory, false);
  }
  const long after = allocations.load();
  EXPECT_TRUE(std::isfinite(total));
  EXPECT_EQ(after - before, 0);
  // The counter sees Eigen's allocations (else the assertion above could not fail).
  const Eigen::VectorXd probe = Eigen::VectorXd::Constant(64, total);
  EXPECT_GT(allocations.load(), after);
  EXPECT_EQ(probe.size(), 64);
}

TEST(Type2Allocation, EgoLikelihoodAndGradientAllocateNothing) {
  ExpectNoAllocation(NoiseModelKind::kEgo);
}

TEST(Type2Allocation, PolarLikelihoodAndGradientAllocateNothing) {
  ExpectNoAllocation(NoiseModelKind::kPolar);
}

}  // namespace
}  // namespace trajbench::analysis
