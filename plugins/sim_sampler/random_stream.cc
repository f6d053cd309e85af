#include "plugins/sim_sampler/random_stream.h"

#include <cmath>
#include <numbers>

namespace trajbench::baselines {
namespace {

constexpr uint64_t kGoldenGamma = 0x9e3779b97f4a7c15ull;

uint64_t Finalize(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

uint64_t DeriveSeed(uint64_t seed, uint64_t index) {
  return Finalize(seed + (index + 1) * kGoldenGamma);
}

uint64_t RandomStream::NextBits() {
  state_ += kGoldenGamma;
  return Finalize(state_);
}

double RandomStream::Uniform() { return static_cast<double>(NextBits() >> 11) * 0x1.0p-53; }

double RandomStream::Normal() {
  const double u1 = 1.0 - Uniform();  // in (0, 1]
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace trajbench::baselines
