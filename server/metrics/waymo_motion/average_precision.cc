#include "server/metrics/waymo_motion/average_precision.h"

#include <algorithm>

namespace trajbench::metrics {

std::vector<PrecisionRecall> PrecisionRecallCurve(std::vector<ApSample> samples,
                                                  int num_ground_truth) {
  std::stable_sort(samples.begin(), samples.end(), [](const ApSample& a, const ApSample& b) {
    if (a.confidence != b.confidence) {
      return a.confidence > b.confidence;
    }
    return !a.true_positive && b.true_positive;
  });
  std::vector<PrecisionRecall> curve;
  curve.reserve(samples.size());
  int true_positives = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].true_positive) {
      ++true_positives;
    }
    curve.push_back({static_cast<double>(true_positives) / static_cast<double>(i + 1),
                     static_cast<double>(true_positives) / num_ground_truth});
  }
  return curve;
}

double AveragePrecision(std::vector<ApSample> samples, int num_ground_truth) {
  if (samples.empty() || num_ground_truth <= 0) {
    return 0.0;
  }
  const std::vector<PrecisionRecall> curve =
      PrecisionRecallCurve(std::move(samples), num_ground_truth);
  std::vector<double> best_precision_from(curve.size());
  double best = 0.0;
  for (size_t i = curve.size(); i-- > 0;) {
    best = std::max(best, curve[i].precision);
    best_precision_from[i] = best;
  }
  double area = 0.0;
  double previous_recall = 0.0;
  for (size_t i = 0; i < curve.size(); ++i) {
    area += (curve[i].recall - previous_recall) * best_precision_from[i];
    previous_recall = curve[i].recall;
  }
  return area;
}

}  // namespace trajbench::metrics
