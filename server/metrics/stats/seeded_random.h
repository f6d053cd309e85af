// Seeded pseudo-random numbers for every random choice of the statistics module (bootstrap
// resampling, random scene subsets), implemented here so that results depend only on the seed and
// never on the standard library's engines or distributions.
//
// SplitMix64: the 64-bit mixing generator (Steele, Lea, Flood 2014); used to expand seeds.
// Xoshiro256StarStar: xoshiro256** (Blackman, Vigna 2018), the workhorse generator. Its state is
// filled from SplitMix64; `ForStream(seed, stream)` gives statistically independent generators for
// one seed (one per bootstrap replicate), so that work can be split over threads in any way
// without changing the numbers drawn.
// UniformBelow(bound): an unbiased integer in [0, bound) for 1 <= bound < 2^32 (multiply-shift with
// rejection of the biased low range), so scene counts up to about four billion.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_SEEDED_RANDOM_H_
#define TRAJBENCH_SERVER_METRICS_STATS_SEEDED_RANDOM_H_

#include <array>
#include <cstdint>

namespace trajbench::metrics {

class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t state) : state_(state) {}

  uint64_t Next() {
    state_ += 0x9E3779B97F4A7C15ULL;
    return Mix(state_);
  }

  // The output function of the generator: a bijective 64-bit hash.
  static uint64_t Mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  uint64_t state_;
};

class Xoshiro256StarStar {
 public:
  explicit Xoshiro256StarStar(uint64_t seed) {
    SplitMix64 expander(seed);
    for (uint64_t& word : state_) word = expander.Next();
  }

  // A generator with the given raw state (not all zero).
  explicit Xoshiro256StarStar(const std::array<uint64_t, 4>& state) : state_(state) {}

  // Generator number `stream` of the family belonging to `seed`.
  static Xoshiro256StarStar ForStream(uint64_t seed, uint64_t stream) {
    return Xoshiro256StarStar(seed ^ SplitMix64::Mix(stream + 0x2545F4914F6CDD1DULL));
  }

  uint64_t Next() {
    const uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
    const uint64_t shifted = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= shifted;
    state_[3] = RotateLeft(state_[3], 45);
    return result;
  }

  // Unbiased integer in [0, bound); requires 1 <= bound < 2^32.
  uint32_t UniformBelow(uint32_t bound) {
    uint64_t product = (Next() >> 32) * bound;
    uint32_t low = static_cast<uint32_t>(product);
    if (low < bound) {
      const uint32_t threshold = static_cast<uint32_t>(-bound) % bound;
      while (low < threshold) {
        product = (Next() >> 32) * bound;
        low = static_cast<uint32_t>(product);
      }
    }
    return static_cast<uint32_t>(product >> 32);
  }

 private:
  static uint64_t RotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

  std::array<uint64_t, 4> state_;
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_SEEDED_RANDOM_H_
