#include "datasets/argoverse2/a2_time_axis.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace trajbench::argoverse2 {
namespace {

using ::testing::DoubleEq;
using ::testing::ElementsAre;

TEST(A2TimestampsSecondsTest, LinspaceInSeconds) {
  EXPECT_THAT(
      A2TimestampsSeconds(1e9, 2e9, 5),
      ElementsAre(DoubleEq(1.0), DoubleEq(1.25), DoubleEq(1.5), DoubleEq(1.75), DoubleEq(2.0)));
}

// The sample scenario: 110 steps over 10.9 s from 315986559459579008 ns, 10 Hz.
TEST(A2TimestampsSecondsTest, SampleScenarioAxis) {
  const double start = 315986559459579008.0;
  const double end = 315986570359579008.0;
  const std::vector<double> seconds = A2TimestampsSeconds(start, end, 110);
  ASSERT_EQ(seconds.size(), 110u);
  EXPECT_EQ(seconds.front(), start / 1e9);
  EXPECT_EQ(seconds.back(), end / 1e9);
  EXPECT_NEAR(seconds[49] - seconds[0], 4.9, 1e-6);
  EXPECT_NEAR(seconds[1] - seconds[0], 0.1, 1e-6);
}

TEST(A2TimestampsSecondsTest, DegenerateCounts) {
  EXPECT_THAT(A2TimestampsSeconds(3e9, 7e9, 1), ElementsAre(DoubleEq(3.0)));
  EXPECT_TRUE(A2TimestampsSeconds(3e9, 7e9, 0).empty());
  EXPECT_TRUE(A2TimestampsSeconds(3e9, 7e9, -4).empty());
}

}  // namespace
}  // namespace trajbench::argoverse2
