#include "server/metrics/stats/robustness_delta.h"

#include <gtest/gtest.h>

namespace trajbench::metrics {
namespace {

MetricAggregate Values(const std::map<std::string, double>& values) {
  MetricAggregate aggregate;
  for (const auto& [key, value] : values) aggregate.values[key].value = value;
  return aggregate;
}

TEST(RobustnessDeltaTest, AbsoluteAndRelativeByHand) {
  // minADE6: ID 1.0 -> OoD 1.5: +0.5, +0.5 / 1.0 = +50 %.
  // minFDE6: ID 2.0 -> OoD 1.0: -1.0, -1.0 / 2.0 = -50 %.
  // missRate: ID 0 -> OoD 0.2: +0.2, relative undefined.
  const auto deltas = RobustnessDeltas(
      Values({{"minADE6", 1.0}, {"minFDE6", 2.0}, {"missRate", 0.0}, {"id", 3.0}}),
      Values({{"minADE6", 1.5}, {"minFDE6", 1.0}, {"missRate", 0.2}, {"ood", 4.0}}));
  ASSERT_EQ(deltas.size(), 3u);
  EXPECT_DOUBLE_EQ(deltas.at("minADE6").absolute, 0.5);
  EXPECT_DOUBLE_EQ(*deltas.at("minADE6").relative_percent, 50.0);
  EXPECT_DOUBLE_EQ(deltas.at("minADE6").id_value, 1.0);
  EXPECT_DOUBLE_EQ(deltas.at("minADE6").ood_value, 1.5);
  EXPECT_DOUBLE_EQ(deltas.at("minFDE6").absolute, -1.0);
  EXPECT_DOUBLE_EQ(*deltas.at("minFDE6").relative_percent, -50.0);
  EXPECT_DOUBLE_EQ(deltas.at("missRate").absolute, 0.2);
  EXPECT_FALSE(deltas.at("missRate").relative_percent.has_value());
  EXPECT_EQ(deltas.count("id"), 0u);
  EXPECT_EQ(deltas.count("ood"), 0u);
}

TEST(RobustnessDeltaTest, NonRoundValues) {
  // OoD 1.016 (QCNet's minFDE6 on WO* in thesis-notes.md) against an ID value of 0.8:
  // Delta = 1.016 - 0.8 = +0.216, relative = 0.216 / 0.8 = +27 %.
  const auto deltas = RobustnessDeltas(Values({{"minFDE6", 0.8}}), Values({{"minFDE6", 1.016}}));
  EXPECT_NEAR(deltas.at("minFDE6").absolute, 0.216, 1e-12);
  EXPECT_NEAR(*deltas.at("minFDE6").relative_percent, 27.0, 1e-9);
}

}  // namespace
}  // namespace trajbench::metrics
