// A small deterministic random stream (SplitMix64) so that the sim_sampler's rollouts depend only
// on the seed, the scene id and the rollout index, on every platform and standard library.
#ifndef TRAJBENCH_PLUGINS_SIM_SAMPLER_RANDOM_STREAM_H_
#define TRAJBENCH_PLUGINS_SIM_SAMPLER_RANDOM_STREAM_H_

#include <cstdint>
#include <string_view>

namespace trajbench::baselines {

// FNV-1a 64-bit hash of `text`.
uint64_t HashText(std::string_view text);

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
