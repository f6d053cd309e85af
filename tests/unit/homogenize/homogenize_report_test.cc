#include "datasets/homogenize/homogenize_report.h"

#include <gtest/gtest.h>

namespace trajbench::homogenize {
namespace {

HomogenizeOutcome Kept(DecisionCounts decisions) {
  HomogenizeOutcome outcome;
  outcome.scene.emplace();
  outcome.decisions = std::move(decisions);
  return outcome;
}

HomogenizeOutcome Dropped(const std::string& reason, DecisionCounts decisions) {
  HomogenizeOutcome outcome;
  outcome.drop_reason = reason;
  outcome.decisions = std::move(decisions);
  return outcome;
}

TEST(HomogenizeReportTest, AddCountsScenesDropsAndDecisions) {
  HomogenizeReport report;
  report.Add(Kept({{"map.road_line.removed", 59}, {"agent_type.TYPE_OTHER->other", 2}}));
  report.Add(Dropped("no_valid_marginal_target", {{"target.skipped_ego", 1}}));
  report.Add(Kept({{"map.road_line.removed", 1}}));
  EXPECT_EQ(report.scenes_in, 3);
  EXPECT_EQ(report.scenes_out, 2);
  EXPECT_EQ(report.dropped, (std::map<std::string, int64_t>{{"no_valid_marginal_target", 1}}));
  EXPECT_EQ(report.decisions, (std::map<std::string, int64_t>{{"agent_type.TYPE_OTHER->other", 2},
                                                              {"map.road_line.removed", 60},
                                                              {"target.skipped_ego", 1}}));
}

TEST(HomogenizeReportTest, MergeSumsEveryCount) {
  HomogenizeReport a;
  a.Add(Kept({{"x", 1}}));
  a.Add(Dropped("too_few_steps", {}));
  HomogenizeReport b;
  b.Add(Dropped("too_few_steps", {{"y", 4}}));
  b.Add(Dropped("not_10hz", {{"x", 2}}));
  a.Merge(b);
  EXPECT_EQ(a.scenes_in, 4);
  EXPECT_EQ(a.scenes_out, 1);
  EXPECT_EQ(a.dropped, (std::map<std::string, int64_t>{{"not_10hz", 1}, {"too_few_steps", 2}}));
  EXPECT_EQ(a.decisions, (std::map<std::string, int64_t>{{"x", 3}, {"y", 4}}));
  // Merging an empty report changes nothing.
  const HomogenizeReport before = a;
  a.Merge(HomogenizeReport{});
  EXPECT_EQ(a.scenes_in, before.scenes_in);
  EXPECT_EQ(a.dropped, before.dropped);
  EXPECT_EQ(a.decisions, before.decisions);
}

}  // namespace
}  // namespace trajbench::homogenize
