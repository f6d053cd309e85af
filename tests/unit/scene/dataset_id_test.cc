#include "datasets/scene/dataset_id.h"

#include <gtest/gtest.h>

namespace trajbench::scene {
namespace {

TEST(DatasetIdTest, ShortNames) {
  EXPECT_EQ(DatasetIdName(DatasetId::kArgoverse2), "a2");
  EXPECT_EQ(DatasetIdName(DatasetId::kWaymo), "wo");
}

TEST(DatasetIdTest, ParseAcceptsShortAndLongNames) {
  EXPECT_EQ(ParseDatasetId("a2"), DatasetId::kArgoverse2);
  EXPECT_EQ(ParseDatasetId("argoverse2"), DatasetId::kArgoverse2);
  EXPECT_EQ(ParseDatasetId("wo"), DatasetId::kWaymo);
  EXPECT_EQ(ParseDatasetId("waymo"), DatasetId::kWaymo);
}

TEST(DatasetIdTest, ParseRejectsOtherStrings) {
  EXPECT_EQ(ParseDatasetId("A2"), std::nullopt);
  EXPECT_EQ(ParseDatasetId("nuscenes"), std::nullopt);
  EXPECT_EQ(ParseDatasetId(""), std::nullopt);
}

}  // namespace
}  // namespace trajbench::scene
