#include "datasets/synthetic/random.h"

#include <gtest/gtest.h>

#include <cmath>

namespace trajbench::synthetic {
namespace {

TEST(RandomTest, SplitMix64MatchesReferenceOutput) {
  // The first outputs of splitmix64 from state 0 (Vigna's reference implementation).
  uint64_t state = 0;
  EXPECT_EQ(SplitMix64(state), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64(state), 0x6e789e6aa1b965f4ULL);
}

TEST(RandomTest, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42);
  Rng b(42);
  Rng c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const uint64_t x = a.Next();
    EXPECT_EQ(x, b.Next());
    differs = differs || x != c.Next();
  }
  EXPECT_TRUE(differs);
}

TEST(RandomTest, DerivedSeedsDependOnEveryLabel) {
  EXPECT_NE(DeriveSeed(1, 0, 0), DeriveSeed(1, 1, 0));
  EXPECT_NE(DeriveSeed(1, 0, 0), DeriveSeed(1, 0, 1));
  EXPECT_NE(DeriveSeed(1, 0, 0), DeriveSeed(2, 0, 0));
  EXPECT_EQ(DeriveSeed(7, 3, 5), DeriveSeed(7, 3, 5));
}

TEST(RandomTest, UniformAndIntegerRanges) {
  Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.Uniform(2.0, 3.0);
    EXPECT_GE(u, 2.0);
    EXPECT_LT(u, 3.0);
    const int k = rng.UniformInt(-2, 2);
    EXPECT_GE(k, -2);
    EXPECT_LE(k, 2);
  }
  EXPECT_EQ(rng.UniformInt(4, 4), 4);
  EXPECT_EQ(rng.UniformInt(4, 1), 4);
}

TEST(RandomTest, NormalHasUnitMoments) {
  // 200000 draws: the standard error of the mean is 0.0022, of the variance 0.0032.
  Rng rng(11);
  const int n = 200000;
  double sum = 0.0;
  double sum2 = 0.0;
  double sum4 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal();
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.08);  // kurtosis of a normal
}

}  // namespace
}  // namespace trajbench::synthetic
