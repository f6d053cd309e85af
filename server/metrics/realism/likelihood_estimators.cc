#include "server/metrics/realism/likelihood_estimators.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

// The Bernoulli estimator is this 2-bin histogram: 0 lands in [-0.5, 0.5), 1 in [0.5, 1.5].
HistogramEstimator BernoulliHistogram(const BernoulliEstimator& bernoulli) {
  HistogramEstimator histogram;
  histogram.min = -0.5f;
  histogram.max = 1.5f;
  histogram.bins = 2;
  histogram.additive_smoothing = bernoulli.additive_smoothing;
  histogram.independent_timesteps = true;
  return histogram;
}

}  // namespace

absl::Status ValidateHistogramEstimator(const HistogramEstimator& histogram, const char* feature) {
  if (histogram.bins < 1 || !std::isfinite(histogram.min) || !std::isfinite(histogram.max) ||
      !(histogram.min < histogram.max) || !std::isfinite(histogram.additive_smoothing) ||
      histogram.additive_smoothing < 0.0f) {
    return absl::InvalidArgumentError(absl::StrCat(
        "realism config: histogram of ", feature, " needs bins >= 1 (got ", histogram.bins,
        "), finite min < max (got ", histogram.min, ", ", histogram.max,
        ") and a finite smoothing >= 0 (got ", histogram.additive_smoothing, ")"));
  }
  return absl::OkStatus();
}

absl::Status ValidateBernoulliEstimator(const BernoulliEstimator& bernoulli, const char* feature) {
  if (!std::isfinite(bernoulli.additive_smoothing) || bernoulli.additive_smoothing < 0.0f) {
    return absl::InvalidArgumentError(absl::StrCat("realism config: Bernoulli estimator of ",
                                                   feature, " needs a finite smoothing >= 0 (got ",
                                                   bernoulli.additive_smoothing, ")"));
  }
  return absl::OkStatus();
}

std::vector<float> HistogramBinEdges(const HistogramEstimator& histogram) {
  const int bins = std::max(histogram.bins, 1);
  const float step = (histogram.max - histogram.min) / static_cast<float>(bins);
  std::vector<float> edges(static_cast<size_t>(bins) + 1);
  edges.front() = histogram.min;
  for (int i = 1; i < bins; ++i) {
    const float offset = static_cast<float>(i) * step;
    edges[static_cast<size_t>(i)] = histogram.min + offset;
  }
  edges.back() = histogram.max;
  return edges;
}

int HistogramBin(const std::vector<float>& edges, float value) {
  const int bins = static_cast<int>(edges.size()) - 1;
  // NaN survives the clip and compares false everywhere: the upper bound is the end.
  const float clipped = std::isnan(value) ? value : std::clamp(value, edges.front(), edges.back());
  const auto upper = std::upper_bound(edges.begin(), edges.end(), clipped);
  const int bin = static_cast<int>(upper - edges.begin()) - 1;
  return std::clamp(bin, 0, bins - 1);
}

HistogramCounts::HistogramCounts(const HistogramEstimator& histogram, bool nan_samples_in_last_bin)
    : histogram_(histogram),
      nan_samples_in_last_bin_(nan_samples_in_last_bin),
      edges_(HistogramBinEdges(histogram)),
      counts_(edges_.size() - 1, 0.0f) {}

void HistogramCounts::Add(float sample) {
  if (std::isnan(sample) && !nan_samples_in_last_bin_) return;
  counts_[static_cast<size_t>(HistogramBin(edges_, sample))] += 1.0f;
}

std::vector<float> HistogramCounts::LogProbabilities() const {
  std::vector<float> log_counts(counts_.size());
  float largest = -std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < counts_.size(); ++k) {
    log_counts[k] = std::log(counts_[k] + histogram_.additive_smoothing);
    largest = std::max(largest, log_counts[k]);
  }
  float total = 0.0f;
  for (const float log_count : log_counts) total += std::exp(log_count - largest);
  const float normaliser = largest + std::log(total);
  for (float& log_count : log_counts) log_count -= normaliser;
  return log_counts;
}

float BernoulliLogProbability(const BernoulliEstimator& bernoulli,
                              const std::vector<uint8_t>& samples, bool value) {
  HistogramCounts counts(BernoulliHistogram(bernoulli), /*nan_samples_in_last_bin=*/true);
  for (const uint8_t sample : samples) counts.Add(sample != 0 ? 1.0f : 0.0f);
  return counts.LogProbabilities()[static_cast<size_t>(counts.Bin(value ? 1.0f : 0.0f))];
}

}  // namespace trajbench::metrics
