// The likelihood estimators of the Sim Agents realism metric (reference/waymo.md section 4): a
// smoothed histogram of the simulated samples of one agent, scored at the logged value, and the
// Bernoulli estimator of a per-agent flag (a 2-bin histogram over [-0.5, 1.5]).
//
// float32 throughout, as the reference computes it (quirk 9): the edges are a float32 linspace,
// and log p(bin) = log-softmax over the bins of log(count + a), evaluated in float32.
// Samples and scored values are clipped to [min, max]; bin k is [edge_k, edge_k+1), the last bin
// closed; a NaN sample falls in the last bin (the reference's upper-bound search, quirk 1).
#ifndef TRAJBENCH_SERVER_METRICS_REALISM_LIKELIHOOD_ESTIMATORS_H_
#define TRAJBENCH_SERVER_METRICS_REALISM_LIKELIHOOD_ESTIMATORS_H_

#include <cstdint>
#include <vector>

#include "absl/status/status.h"
#include "server/metrics/realism/realism_config.h"

namespace trajbench::metrics {

// InvalidArgument naming `feature` unless bins >= 1, min < max (both finite) and the smoothing is
// finite and >= 0.
absl::Status ValidateHistogramEstimator(const HistogramEstimator& histogram, const char* feature);
absl::Status ValidateBernoulliEstimator(const BernoulliEstimator& bernoulli, const char* feature);

// float32 linspace(min, max, bins + 1): edge_i = min + i * ((max - min) / bins), both ends exact.
std::vector<float> HistogramBinEdges(const HistogramEstimator& histogram);

// The bin of `value` after clipping to [edges.front(), edges.back()]; NaN gives the last bin.
int HistogramBin(const std::vector<float>& edges, float value);

// Counts of one histogram, then the smoothed log probabilities of its bins.
class HistogramCounts {
 public:
  // `nan_samples_in_last_bin` false drops NaN samples instead (the corrected reading of quirk 1).
  HistogramCounts(const HistogramEstimator& histogram, bool nan_samples_in_last_bin);

  void Add(float sample);
  // log p of every bin: log-softmax of log(count + a), in float32.
  std::vector<float> LogProbabilities() const;
  int Bin(float value) const { return HistogramBin(edges_, value); }

 private:
  HistogramEstimator histogram_;
  bool nan_samples_in_last_bin_;
  std::vector<float> edges_;
  std::vector<float> counts_;
};

// log p(value) under the Bernoulli estimator of `samples` (each 0 or 1).
float BernoulliLogProbability(const BernoulliEstimator& bernoulli,
                              const std::vector<uint8_t>& samples, bool value);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_REALISM_LIKELIHOOD_ESTIMATORS_H_
