// Average precision of the WO motion metrics, from (confidence, true positive) samples of one
// trajectory-type bucket and the number of ground truth objects of that bucket.
//
// PrecisionRecallCurve sorts the samples by confidence, highest first; among equal confidences
// the false positives come first (the pessimistic order of the reference). Entry i is the
// precision (true positives so far / (i + 1)) and recall (true positives so far /
// num_ground_truth) after sample i.
//
// AveragePrecision is the area under the interpolated curve: each recall increment is weighted by
// the highest precision reached at that recall or any later one. It is 0 without samples or with
// num_ground_truth <= 0.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_AVERAGE_PRECISION_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_AVERAGE_PRECISION_H_

#include <vector>

namespace trajbench::metrics {

struct ApSample {
  double confidence = 0.0;
  bool true_positive = false;
};

struct PrecisionRecall {
  double precision = 0.0;
  double recall = 0.0;
};

std::vector<PrecisionRecall> PrecisionRecallCurve(std::vector<ApSample> samples,
                                                  int num_ground_truth);

double AveragePrecision(std::vector<ApSample> samples, int num_ground_truth);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_AVERAGE_PRECISION_H_
