#include "server/metrics/stats/scene_subsets.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> Ids(int n) {
  std::vector<std::string> ids;
  for (int i = 0; i < n; ++i) ids.push_back(absl::StrCat("scene_", 1000 + i));
  return ids;
}

TEST(SelectR20PTest, SizeIsRoundedFifth) {
  // round(n / 5): 25 -> 5, 7 -> 1 (1.4), 8 -> 2 (1.6), 3 -> 1 (0.6), 2 -> 0 (0.4), 0 -> 0,
  // 25,000 -> 5,000 (the A2 R20P size in thesis-notes.md).
  const std::map<int, size_t> expected = {{25, 5}, {7, 1}, {8, 2},       {3, 1},
                                          {2, 0},  {0, 0}, {25000, 5000}};
  for (const auto& [n, size] : expected) {
    const auto chosen = SelectR20P(Ids(n), 1);
    ASSERT_TRUE(chosen.ok()) << chosen.status();
    EXPECT_EQ(chosen->size(), size) << "n = " << n;
  }
}

TEST(SelectR20PTest, SortedUniqueSubsetDeterministicBySeed) {
  const std::vector<std::string> ids = Ids(100);
  const auto first = SelectR20P(ids, 7);
  const auto again = SelectR20P(ids, 7);
  const auto other_seed = SelectR20P(ids, 8);
  ASSERT_TRUE(first.ok() && again.ok() && other_seed.ok());
  EXPECT_EQ(*first, *again);
  // Two independent 20-of-100 draws coincide with probability 1 / C(100, 20) ~ 2e-21.
  EXPECT_NE(*first, *other_seed);
  EXPECT_TRUE(std::is_sorted(first->begin(), first->end()));
  EXPECT_EQ(std::set<std::string>(first->begin(), first->end()).size(), 20u);
  for (const std::string& id : *first) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  }
}

TEST(SelectR20PTest, IndependentOfInputOrder) {
  std::vector<std::string> ids = Ids(60);
  const auto sorted_input = SelectR20P(ids, 3);
  std::reverse(ids.begin(), ids.end());
  const auto reversed_input = SelectR20P(ids, 3);
  std::rotate(ids.begin(), ids.begin() + 17, ids.end());
  const auto rotated_input = SelectR20P(ids, 3);
  ASSERT_TRUE(sorted_input.ok() && reversed_input.ok() && rotated_input.ok());
  EXPECT_EQ(*sorted_input, *reversed_input);
  EXPECT_EQ(*sorted_input, *rotated_input);
}

TEST(SelectR20PTest, EveryScenePickedWithProbabilityOneFifth) {
  // Over 1,000 seeds, 2 of 10 ids each time: each id is picked ~ Binomial(1000, 0.2) times, mean
  // 200, sd 12.6; tolerance 60 (~4.7 sd). A biased shuffle (e.g. swapping with any position) fails
  // this.
  std::map<std::string, int> picks;
  for (uint64_t seed = 0; seed < 1000; ++seed) {
    const auto chosen = SelectR20P(Ids(10), seed);
    ASSERT_TRUE(chosen.ok());
    for (const std::string& id : *chosen) ++picks[id];
  }
  ASSERT_EQ(picks.size(), 10u);
  for (const auto& [id, count] : picks) EXPECT_NEAR(count, 200, 60) << id;
}

TEST(SelectRandomScenesTest, RejectsRepeatedIdsAndTooLargeCounts) {
  const auto repeated = SelectR20P({"a", "b", "a"}, 0);
  EXPECT_EQ(repeated.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(repeated.status().message()), HasSubstr("scene id a is repeated"));
  EXPECT_EQ(SelectRandomScenes({"a", "b"}, 3, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(SelectRandomScenes({"a", ""}, 1, 0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(SelectC500Test, PicksLowestScoresTiesBySceneId) {
  // Ascending by (score, id): b 0.1, d 0.1, e 0.3, c 0.5, a 0.9.
  const std::map<std::string, double> scores = {
      {"a", 0.9}, {"b", 0.1}, {"c", 0.5}, {"d", 0.1}, {"e", 0.3}};
  auto chosen = SelectC500(scores, 3);
  ASSERT_TRUE(chosen.ok());
  EXPECT_THAT(*chosen, ElementsAre("b", "d", "e"));
  chosen = SelectC500(scores, 1);
  ASSERT_TRUE(chosen.ok());
  EXPECT_THAT(*chosen, ElementsAre("b"));
  chosen = SelectC500(scores, 4);
  ASSERT_TRUE(chosen.ok());
  EXPECT_THAT(*chosen, ElementsAre("b", "c", "d", "e"));  // returned sorted by id
}

TEST(SelectC500Test, CountLargerThanScenesTakesAll) {
  const auto chosen = SelectC500({{"z", 0.4}, {"y", 0.2}});
  ASSERT_TRUE(chosen.ok());
  EXPECT_THAT(*chosen, ElementsAre("y", "z"));
}

TEST(SelectC500Test, DefaultCountIs500) {
  // 600 scenes with score = index / 600: the 500 lowest are indices 0..499.
  std::map<std::string, double> scores;
  for (int i = 0; i < 600; ++i) scores[absl::StrCat("scene_", 1000 + i)] = i / 600.0;
  const auto chosen = SelectC500(scores);
  ASSERT_TRUE(chosen.ok());
  ASSERT_EQ(chosen->size(), 500u);
  EXPECT_EQ(chosen->front(), "scene_1000");
  EXPECT_EQ(chosen->back(), "scene_1499");
}

TEST(SelectC500Test, NonFiniteScoreIsAnErrorNamingTheScene) {
  const auto chosen = SelectC500({{"ok", 0.5}, {"broken", std::nan("")}});
  EXPECT_EQ(chosen.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(chosen.status().message()), HasSubstr("broken"));
}

TEST(FilterScenesTest, KeepsOnlyTheChosenRows) {
  // Scenes with minADE6 1, 2, 3, 4; subset {s1, s3} -> (2 + 4) / 2 = 3.
  MetricAccumulator accumulator;
  for (int i = 0; i < 4; ++i) {
    SceneMetrics scene;
    scene.scene_id = absl::StrCat("s", i);
    scene.Set("minADE6", i + 1.0);
    ASSERT_TRUE(accumulator.Add(scene).ok());
  }
  const auto subset = FilterScenes(accumulator, {"s3", "s1", "s3"});
  ASSERT_TRUE(subset.ok()) << subset.status();
  EXPECT_EQ(subset->size(), 2);
  EXPECT_DOUBLE_EQ(subset->Aggregate().values.at("minADE6").value, 3.0);
  const auto missing = FilterScenes(accumulator, {"s1", "s7"});
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("s7"));
}

}  // namespace
}  // namespace trajbench::metrics
