#include "server/metrics/realism/feature_likelihoods.h"

#include <cmath>
#include <cstddef>
#include <limits>

#include "server/metrics/realism/likelihood_estimators.h"

namespace trajbench::metrics {
namespace {

size_t SimIndex(const FeatureShape& shape, int rollout, int agent, int step) {
  return (static_cast<size_t>(rollout) * static_cast<size_t>(shape.num_evaluated) +
          static_cast<size_t>(agent)) *
             static_cast<size_t>(shape.num_steps) +
         static_cast<size_t>(step);
}

size_t LogIndex(const FeatureShape& shape, int agent, int step) {
  return static_cast<size_t>(agent) * static_cast<size_t>(shape.num_steps) +
         static_cast<size_t>(step);
}

// exp(sum / count) with the mean rounded to float32; NaN for an empty mean.
float ExpOfMean(double sum, long count) {
  if (count == 0) return std::numeric_limits<float>::quiet_NaN();
  const float mean = static_cast<float>(sum / static_cast<double>(count));
  return std::exp(mean);
}

}  // namespace

float TimeSeriesLikelihood(const HistogramEstimator& histogram, bool nan_samples_in_last_bin,
                           const std::vector<float>& log_values,
                           const std::vector<float>& sim_values, const std::vector<uint8_t>& mask,
                           const FeatureShape& shape) {
  double sum = 0.0;
  long count = 0;
  for (int e = 0; e < shape.num_evaluated; ++e) {
    bool any_masked = false;
    for (int t = 0; t < shape.num_steps; ++t) any_masked |= mask[LogIndex(shape, e, t)] != 0;
    if (!any_masked) continue;
    if (histogram.independent_timesteps) {
      HistogramCounts counts(histogram, nan_samples_in_last_bin);
      for (int r = 0; r < shape.num_rollouts; ++r) {
        for (int t = 0; t < shape.num_steps; ++t) counts.Add(sim_values[SimIndex(shape, r, e, t)]);
      }
      const std::vector<float> log_p = counts.LogProbabilities();
      for (int t = 0; t < shape.num_steps; ++t) {
        const size_t cell = LogIndex(shape, e, t);
        if (mask[cell] == 0) continue;
        sum += log_p[static_cast<size_t>(counts.Bin(log_values[cell]))];
        ++count;
      }
    } else {
      for (int t = 0; t < shape.num_steps; ++t) {
        const size_t cell = LogIndex(shape, e, t);
        if (mask[cell] == 0) continue;
        HistogramCounts counts(histogram, nan_samples_in_last_bin);
        for (int r = 0; r < shape.num_rollouts; ++r) {
          counts.Add(sim_values[SimIndex(shape, r, e, t)]);
        }
        sum += counts.LogProbabilities()[static_cast<size_t>(counts.Bin(log_values[cell]))];
        ++count;
      }
    }
  }
  return ExpOfMean(sum, count);
}

std::vector<uint8_t> AnyOverMaskedSteps(const std::vector<uint8_t>& flags,
                                        const std::vector<uint8_t>& mask,
                                        const FeatureShape& shape) {
  std::vector<uint8_t> any(
      static_cast<size_t>(shape.num_rollouts) * static_cast<size_t>(shape.num_evaluated), 0);
  for (int r = 0; r < shape.num_rollouts; ++r) {
    for (int e = 0; e < shape.num_evaluated; ++e) {
      uint8_t flagged = 0;
      for (int t = 0; t < shape.num_steps; ++t) {
        flagged |= static_cast<uint8_t>(mask[LogIndex(shape, e, t)] != 0 &&
                                        flags[SimIndex(shape, r, e, t)] != 0);
      }
      any[static_cast<size_t>(r) * static_cast<size_t>(shape.num_evaluated) +
          static_cast<size_t>(e)] = flagged;
    }
  }
  return any;
}

float ScenarioLevelLikelihood(const BernoulliEstimator& bernoulli,
                              const std::vector<uint8_t>& log_flags,
                              const std::vector<uint8_t>& sim_flags,
                              const std::vector<uint8_t>& agent_mask, const FeatureShape& shape) {
  double sum = 0.0;
  long count = 0;
  std::vector<uint8_t> samples(static_cast<size_t>(shape.num_rollouts));
  for (int e = 0; e < shape.num_evaluated; ++e) {
    if (agent_mask[static_cast<size_t>(e)] == 0) continue;
    for (int r = 0; r < shape.num_rollouts; ++r) {
      samples[static_cast<size_t>(r)] =
          sim_flags[static_cast<size_t>(r) * static_cast<size_t>(shape.num_evaluated) +
                    static_cast<size_t>(e)];
    }
    sum += BernoulliLogProbability(bernoulli, samples, log_flags[static_cast<size_t>(e)] != 0);
    ++count;
  }
  return ExpOfMean(sum, count);
}

}  // namespace trajbench::metrics
