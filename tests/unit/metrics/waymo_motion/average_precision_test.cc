#include "server/metrics/waymo_motion/average_precision.h"

#include <gtest/gtest.h>

#include <vector>

namespace trajbench::metrics {
namespace {

void ExpectCurve(const std::vector<PrecisionRecall>& curve,
                 const std::vector<PrecisionRecall>& expected) {
  ASSERT_EQ(curve.size(), expected.size());
  for (size_t i = 0; i < curve.size(); ++i) {
    EXPECT_NEAR(curve[i].precision, expected[i].precision, 1e-12) << "entry " << i;
    EXPECT_NEAR(curve[i].recall, expected[i].recall, 1e-12) << "entry " << i;
  }
}

// Samples of the reference test ComputePrCurve, 6 ground truths. Sorted by confidence:
// .8 T, .7 F, .5 F, .4 T, .3 T, .2 T -> precision 1, 1/2, 1/3, 2/4, 3/5, 4/6 and recall
// 1/6, 1/6, 1/6, 2/6, 3/6, 4/6.
TEST(PrecisionRecallCurveTest, SortsByConfidence) {
  const std::vector<ApSample> samples = {{.3, true}, {.7, false}, {.4, true},
                                         {.8, true}, {.5, false}, {.2, true}};
  ExpectCurve(PrecisionRecallCurve(samples, 6), {{1.0, 1.0 / 6},
                                                 {0.5, 1.0 / 6},
                                                 {1.0 / 3, 1.0 / 6},
                                                 {0.5, 1.0 / 3},
                                                 {3.0 / 5, 0.5},
                                                 {2.0 / 3, 2.0 / 3}});
}

// Reference test ComputePrCurveEqualConfidences: among the five samples at .5 the three false
// positives come first: T F F F T T -> precision 1, 1/2, 1/3, 1/4, 2/5, 3/6.
TEST(PrecisionRecallCurveTest, TiesPutFalsePositivesFirst) {
  const std::vector<ApSample> samples = {{.8, true}, {.5, false}, {.5, true},
                                         {.5, true}, {.5, false}, {.5, false}};
  ExpectCurve(PrecisionRecallCurve(samples, 6), {{1.0, 1.0 / 6},
                                                 {0.5, 1.0 / 6},
                                                 {1.0 / 3, 1.0 / 6},
                                                 {0.25, 1.0 / 6},
                                                 {0.4, 1.0 / 3},
                                                 {0.5, 0.5}});
}

// waymo.md 6.6 (reference ComputeMeanAveragePrecision): sorted .8 T, .7 T, .5 F, .4 F, .3 T,
// .2 F with 4 ground truths: recall steps of 1/4 at precisions 1, 1 and 3/5 (the best precision
// from the third hit on) -> 0.25 + 0.25 + 0.15 = 0.65.
TEST(AveragePrecisionTest, ReferenceCase) {
  const std::vector<ApSample> samples = {{.3, true}, {.7, true},  {.4, false},
                                         {.8, true}, {.5, false}, {.2, false}};
  EXPECT_NEAR(AveragePrecision(samples, 4), 0.65, 1e-12);
}

// waymo.md 6.6 (reference ComputeMeanAveragePrecisionEqualConfidences): T F F F T T with 6 ground
// truths: recall 1/6 at interpolated precision 1, then two steps of 1/6 at 1/2 -> 1/6 + 1/12 +
// 1/12 = 1/3.
TEST(AveragePrecisionTest, ReferenceTieCase) {
  const std::vector<ApSample> samples = {{.8, true}, {.5, false}, {.5, true},
                                         {.5, true}, {.5, false}, {.5, false}};
  EXPECT_NEAR(AveragePrecision(samples, 6), 1.0 / 3, 1e-12);
}

// One hit of two ground truths: recall 1/2 at precision 1 -> 0.5.
TEST(AveragePrecisionTest, UnfoundGroundTruthLowersRecall) {
  EXPECT_DOUBLE_EQ(AveragePrecision({{0.9, true}, {0.1, false}}, 2), 0.5);
}

TEST(AveragePrecisionTest, ZeroWithoutSamplesOrGroundTruth) {
  EXPECT_EQ(AveragePrecision({}, 3), 0.0);
  EXPECT_EQ(AveragePrecision({{0.5, true}}, 0), 0.0);
}

}  // namespace
}  // namespace trajbench::metrics
