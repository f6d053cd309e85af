// A small portable pseudo-random generator for the synthetic scenes: xoshiro256** seeded through
// splitmix64, with uniform, integer, Bernoulli and normal draws implemented here (not with the
// <random> distributions, whose output differs between standard libraries). The same seed gives
// the same sequence on every machine with IEEE doubles (the normal draw uses std::log, std::sqrt
// and std::cos/sin only through the Box-Muller transform).
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_RANDOM_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_RANDOM_H_

#include <array>
#include <cstdint>

namespace trajbench::synthetic {

// One splitmix64 step: advances `state` and returns the next output.
uint64_t SplitMix64(uint64_t& state);

// A seed for an independent stream, mixed from a base seed and two stream labels.
uint64_t DeriveSeed(uint64_t seed, uint64_t a, uint64_t b);

class Rng {
 public:
  explicit Rng(uint64_t seed);

  // The next 64 random bits (xoshiro256**).
  uint64_t Next();
  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  // Uniform integer in [lo, hi] (inclusive); lo when hi < lo.
  int UniformInt(int lo, int hi);
  // True with probability p.
  bool Bernoulli(double p);
  // Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double Normal();
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }

 private:
  std::array<uint64_t, 4> state_{};
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_RANDOM_H_
