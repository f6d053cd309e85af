#include "server/metrics/stats/seeded_random.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace trajbench::metrics {
namespace {

TEST(SplitMix64Test, MatchesPublishedOutputForSeedZero) {
  // The reference generator's first two outputs for seed 0, as published with the algorithm.
  SplitMix64 generator(0);
  EXPECT_EQ(generator.Next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(generator.Next(), 0x6E789E6AA1B965F4ULL);
}

TEST(Xoshiro256StarStarTest, FirstOutputsFromKnownState) {
  // State {1, 2, 3, 4}. Output 1: rotl(2 * 5, 7) * 9 = 1280 * 9 = 11520. The update then gives
  // s2 = 3 ^ 1 = 2, s3 = 4 ^ 2 = 6, s1 = 2 ^ 2 = 0, s0 = 1 ^ 6 = 7, so output 2 = rotl(0, 7) * 9 =
  // 0. Output 3 (1509978240) is the value listed with the reference implementation's test vectors.
  Xoshiro256StarStar generator(std::array<uint64_t, 4>{1, 2, 3, 4});
  EXPECT_EQ(generator.Next(), 11520u);
  EXPECT_EQ(generator.Next(), 0u);
  EXPECT_EQ(generator.Next(), 1509978240u);
}

TEST(Xoshiro256StarStarTest, StreamsAreReproducibleAndDistinct) {
  Xoshiro256StarStar a = Xoshiro256StarStar::ForStream(7, 3);
  Xoshiro256StarStar b = Xoshiro256StarStar::ForStream(7, 3);
  Xoshiro256StarStar other_stream = Xoshiro256StarStar::ForStream(7, 4);
  Xoshiro256StarStar other_seed = Xoshiro256StarStar::ForStream(8, 3);
  const uint64_t first = a.Next();
  EXPECT_EQ(first, b.Next());
  EXPECT_NE(first, other_stream.Next());
  EXPECT_NE(first, other_seed.Next());
}

TEST(Xoshiro256StarStarTest, UniformBelowStaysInRangeAndIsFlat) {
  // 60,000 draws over 6 values: each count ~ Binomial(60000, 1/6), mean 10,000, sd ~ 91; a
  // tolerance of 500 is about 5.5 sd.
  Xoshiro256StarStar generator(42);
  std::array<int, 6> counts{};
  for (int i = 0; i < 60000; ++i) {
    const uint32_t value = generator.UniformBelow(6);
    ASSERT_LT(value, 6u);
    ++counts[value];
  }
  for (int count : counts) EXPECT_NEAR(count, 10000, 500);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(generator.UniformBelow(1), 0u);
}

}  // namespace
}  // namespace trajbench::metrics
