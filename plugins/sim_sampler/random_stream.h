// A small deterministic random stream (SplitMix64) so that the sim_sampler's rollouts depend only
// on the request seed, the rollout index and the output slot, on every platform and standard
// library. Streams for sub-units (rollouts, agents) are derived with DeriveSeed, so neighbouring
// indices give unrelated streams.
#ifndef TRAJBENCH_PLUGINS_SIM_SAMPLER_RANDOM_STREAM_H_
#define TRAJBENCH_PLUGINS_SIM_SAMPLER_RANDOM_STREAM_H_

#include <cstdint>

namespace trajbench::baselines {

// The SplitMix64 output of `seed + (index + 1) * golden-ratio constant`: the seed of sub-stream
// `index` of the stream seeded by `seed`.
uint64_t DeriveSeed(uint64_t seed, uint64_t index);

class RandomStream {
 public:
  explicit RandomStream(uint64_t seed) : state_(seed) {}

  uint64_t NextBits();
  // Uniform in [0, 1).
  double Uniform();
  // Standard normal (Box-Muller, one value per call).
  double Normal();

 private:
  uint64_t state_;
};

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_SIM_SAMPLER_RANDOM_STREAM_H_
