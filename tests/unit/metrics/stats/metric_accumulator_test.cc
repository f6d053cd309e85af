#include "server/metrics/stats/metric_accumulator.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::metrics {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

SceneMetrics Scene(const std::string& id, double min_ade, double missed, double actors) {
  SceneMetrics scene;
  scene.scene_id = id;
  scene.Set("minADE6", min_ade);
  scene.SetRatio("actorMR", missed, actors);
  return scene;
}

TEST(MetricAccumulatorTest, MeanForPerSceneValuesPooledRateForRatios) {
  // s1: minADE 1, 1 of 4 actors missed; s2: minADE 3, 1 of 1 actor missed.
  // minADE6 = (1 + 3) / 2 = 2. actorMR pooled = (1 + 1) / (4 + 1) = 0.4 (the mean of the per-scene
  // rates would be (0.25 + 1) / 2 = 0.625). "only_s2" exists in one scene only.
  MetricAccumulator accumulator;
  ASSERT_TRUE(accumulator.Add(Scene("s1", 1.0, 1.0, 4.0)).ok());
  SceneMetrics s2 = Scene("s2", 3.0, 1.0, 1.0);
  s2.Set("only_s2", 7.0);
  ASSERT_TRUE(accumulator.Add(s2).ok());

  const MetricAggregate aggregate = accumulator.Aggregate();
  EXPECT_EQ(aggregate.scene_count, 2);
  EXPECT_DOUBLE_EQ(aggregate.values.at("minADE6").value, 2.0);
  EXPECT_EQ(aggregate.values.at("minADE6").scenes, 2);
  EXPECT_DOUBLE_EQ(aggregate.values.at("actorMR").value, 0.4);
  EXPECT_DOUBLE_EQ(aggregate.values.at("actorMR").sum, 2.0);
  EXPECT_DOUBLE_EQ(aggregate.values.at("actorMR").weight, 5.0);
  EXPECT_DOUBLE_EQ(aggregate.values.at("only_s2").value, 7.0);
  EXPECT_EQ(aggregate.values.at("only_s2").scenes, 1);
}

TEST(MetricAccumulatorTest, CurvesAverageStepWiseOverScenesThatHaveTheStep) {
  // s1 = [1, 2, 3], s2 = [3, 4]: step 0 (1 + 3) / 2 = 2, step 1 (2 + 4) / 2 = 3, step 2 only s1
  // = 3. s3 has no curve and does not count.
  MetricAccumulator accumulator;
  SceneMetrics s1, s2, s3;
  s1.scene_id = "s1";
  s1.curves["ade_at_step"] = {1.0, 2.0, 3.0};
  s2.scene_id = "s2";
  s2.curves["ade_at_step"] = {3.0, 4.0};
  s3.scene_id = "s3";
  s3.Set("minADE6", 1.0);
  ASSERT_TRUE(accumulator.Add(s1).ok());
  ASSERT_TRUE(accumulator.Add(s2).ok());
  ASSERT_TRUE(accumulator.Add(s3).ok());
  const MetricAggregate aggregate = accumulator.Aggregate();
  const AggregateCurve& curve = aggregate.curves.at("ade_at_step");
  EXPECT_THAT(curve.mean, ElementsAre(2.0, 3.0, 3.0));
  EXPECT_THAT(curve.scenes, ElementsAre(2, 2, 1));
}

TEST(MetricAccumulatorTest, MergeEqualsAddingAllScenesInAnyOrder) {
  // Values chosen so that the floating-point sums depend on the order of addition (0.1, 0.2, 0.3,
  // ...); the accumulator orders rows by id, so all three builds must agree bit for bit.
  std::vector<SceneMetrics> scenes;
  for (int i = 0; i < 9; ++i) {
    SceneMetrics scene = Scene(absl::StrCat("scene_", i), 0.1 * (i + 1), i % 3, 1.0 + i % 4);
    scene.curves["fde_at_step"] = std::vector<double>(1 + i % 3, 0.3 * i);
    scenes.push_back(scene);
  }
  MetricAccumulator all;
  for (const SceneMetrics& scene : scenes) ASSERT_TRUE(all.Add(scene).ok());
  MetricAccumulator first_part, second_part;
  for (int i = 8; i >= 0; --i) {
    ASSERT_TRUE((i % 2 == 0 ? first_part : second_part).Add(scenes[i]).ok());
  }
  MetricAccumulator merged_ab = first_part;
  ASSERT_TRUE(merged_ab.Merge(second_part).ok());
  MetricAccumulator merged_ba = second_part;
  ASSERT_TRUE(merged_ba.Merge(first_part).ok());

  const MetricAggregate expected = all.Aggregate();
  for (const MetricAccumulator* merged : {&merged_ab, &merged_ba}) {
    EXPECT_EQ(merged->size(), 9);
    const MetricAggregate actual = merged->Aggregate();
    ASSERT_EQ(actual.values.size(), expected.values.size());
    for (const auto& [key, value] : expected.values) {
      EXPECT_EQ(actual.values.at(key).value, value.value) << key;
      EXPECT_EQ(actual.values.at(key).scenes, value.scenes) << key;
    }
    EXPECT_EQ(actual.curves.at("fde_at_step").mean, expected.curves.at("fde_at_step").mean);
  }
  // And the merged value is the hand-computed one: minADE6 = 0.1 (1 + ... + 9) / 9 = 0.5.
  EXPECT_NEAR(merged_ab.Aggregate().values.at("minADE6").value, 0.5, 1e-12);
}

TEST(MetricAccumulatorTest, DuplicateSceneIdIsAnErrorNamingTheId) {
  MetricAccumulator accumulator;
  ASSERT_TRUE(accumulator.Add(Scene("a2_0042", 1.0, 0.0, 1.0)).ok());
  const absl::Status status = accumulator.Add(Scene("a2_0042", 2.0, 0.0, 1.0));
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("a2_0042"));
  EXPECT_EQ(accumulator.size(), 1);
  EXPECT_DOUBLE_EQ(accumulator.Aggregate().values.at("minADE6").value, 1.0);
}

TEST(MetricAccumulatorTest, MergeWithSharedSceneFailsAndAddsNothing) {
  MetricAccumulator left, right;
  ASSERT_TRUE(left.Add(Scene("a", 1.0, 0.0, 1.0)).ok());
  ASSERT_TRUE(right.Add(Scene("b", 1.0, 0.0, 1.0)).ok());
  ASSERT_TRUE(right.Add(Scene("a", 1.0, 0.0, 1.0)).ok());
  const absl::Status status = left.Merge(right);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("duplicate scene id a"));
  EXPECT_EQ(left.size(), 1);
  EXPECT_FALSE(left.Contains("b"));
}

TEST(MetricAccumulatorTest, RejectsInvalidRowsNamingSceneAndKey) {
  MetricAccumulator accumulator;
  SceneMetrics zero_weight;
  zero_weight.scene_id = "s9";
  zero_weight.SetRatio("actorMR", 0.0, 0.0);
  absl::Status status = accumulator.Add(zero_weight);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(status.message()), HasSubstr("scene s9, metric actorMR"));

  SceneMetrics not_finite;
  not_finite.scene_id = "s10";
  not_finite.Set("minFDE6", std::nan(""));
  EXPECT_EQ(accumulator.Add(not_finite).code(), absl::StatusCode::kInvalidArgument);

  SceneMetrics bad_curve;
  bad_curve.scene_id = "s11";
  bad_curve.curves["ade_at_step"] = {1.0, INFINITY};
  status = accumulator.Add(bad_curve);
  EXPECT_THAT(std::string(status.message()), HasSubstr("curve ade_at_step, step 1"));

  SceneMetrics no_id;
  no_id.Set("minADE6", 1.0);
  EXPECT_EQ(accumulator.Add(no_id).code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(accumulator.size(), 0);
}

}  // namespace
}  // namespace trajbench::metrics
