#include "datasets/argoverse2/column_layout.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using ::testing::HasSubstr;

SchemaElement Root(int32_t children) {
  SchemaElement root;
  root.name = "schema";
  root.num_children = children;
  return root;
}

SchemaElement Leaf(const std::string& name, PhysicalType type, Repetition repetition) {
  SchemaElement leaf;
  leaf.name = name;
  leaf.type = type;
  leaf.repetition_type = repetition;
  return leaf;
}

SchemaElement Group(const std::string& name, Repetition repetition, int32_t children,
                    std::optional<ConvertedType> converted = std::nullopt) {
  SchemaElement group;
  group.name = name;
  group.repetition_type = repetition;
  group.num_children = children;
  group.converted_type = converted;
  return group;
}

TEST(ResolveColumnLayoutsTest, ResolvesFlatColumns) {
  SchemaElement map_id = Leaf("map_id", PhysicalType::kInt64, Repetition::kOptional);
  map_id.converted_type = ConvertedType::kUint64;
  absl::StatusOr<std::vector<ColumnLayout>> layouts = ResolveColumnLayouts(
      {Root(2), Leaf("timestep", PhysicalType::kInt64, Repetition::kRequired), map_id});
  ASSERT_TRUE(layouts.ok()) << layouts.status();
  ASSERT_EQ(layouts->size(), 2u);
  EXPECT_EQ((*layouts)[0].name, "timestep");
  EXPECT_EQ((*layouts)[0].max_definition_level, 0);
  EXPECT_FALSE((*layouts)[0].is_list);
  EXPECT_EQ((*layouts)[1].max_definition_level, 1);
  EXPECT_EQ((*layouts)[1].converted_type, ConvertedType::kUint64);
  EXPECT_EQ((*layouts)[1].repetition, Repetition::kOptional);
}

// optional group x (LIST) { repeated group list { optional double element; } }: definition
// levels 0 null list, 1 empty list, 2 null element, 3 value.
TEST(ResolveColumnLayoutsTest, ResolvesTheThreeLevelList) {
  absl::StatusOr<std::vector<ColumnLayout>> layouts = ResolveColumnLayouts(
      {Root(2), Group("predicted_trajectory_x", Repetition::kOptional, 1, ConvertedType::kList),
       Group("list", Repetition::kRepeated, 1),
       Leaf("element", PhysicalType::kDouble, Repetition::kOptional),
       Leaf("track_id", PhysicalType::kByteArray, Repetition::kRequired)});
  ASSERT_TRUE(layouts.ok()) << layouts.status();
  ASSERT_EQ(layouts->size(), 2u);
  const ColumnLayout& list = (*layouts)[0];
  EXPECT_EQ(list.name, "predicted_trajectory_x");
  EXPECT_EQ(list.path, "predicted_trajectory_x.list.element");
  EXPECT_TRUE(list.is_list);
  EXPECT_EQ(list.physical_type, PhysicalType::kDouble);
  EXPECT_EQ(list.list_definition_level, 1);
  EXPECT_EQ(list.max_definition_level, 3);
  EXPECT_EQ(list.max_repetition_level, 1);
  EXPECT_EQ((*layouts)[1].name, "track_id");
}

TEST(ResolveColumnLayoutsTest, ResolvesARequiredListOfRequiredElements) {
  SchemaElement list = Group("x", Repetition::kRequired, 1);
  list.logical_type = LogicalType{LogicalTypeKind::kList};
  absl::StatusOr<std::vector<ColumnLayout>> layouts =
      ResolveColumnLayouts({Root(1), list, Group("list", Repetition::kRepeated, 1),
                            Leaf("item", PhysicalType::kFloat, Repetition::kRequired)});
  ASSERT_TRUE(layouts.ok()) << layouts.status();
  EXPECT_EQ((*layouts)[0].list_definition_level, 0);
  EXPECT_EQ((*layouts)[0].max_definition_level, 1);
}

TEST(ResolveColumnLayoutsTest, ResolvesTwoLevelAndRepeatedPrimitiveLists) {
  absl::StatusOr<std::vector<ColumnLayout>> layouts =
      ResolveColumnLayouts({Root(2), Group("a", Repetition::kOptional, 1, ConvertedType::kList),
                            Leaf("array", PhysicalType::kInt32, Repetition::kRepeated),
                            Leaf("b", PhysicalType::kInt64, Repetition::kRepeated)});
  ASSERT_TRUE(layouts.ok()) << layouts.status();
  EXPECT_EQ((*layouts)[0].max_definition_level, 2);
  EXPECT_EQ((*layouts)[0].list_definition_level, 1);
  EXPECT_TRUE((*layouts)[1].is_list);
  EXPECT_EQ((*layouts)[1].repetition, Repetition::kRepeated);
  EXPECT_EQ((*layouts)[1].max_definition_level, 1);
  EXPECT_EQ((*layouts)[1].list_definition_level, 0);
}

void ExpectUnsupported(const std::vector<SchemaElement>& schema, const std::string& what) {
  absl::StatusOr<std::vector<ColumnLayout>> layouts = ResolveColumnLayouts(schema);
  ASSERT_FALSE(layouts.ok());
  EXPECT_EQ(layouts.status().code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(layouts.status().message()), HasSubstr(what));
}

TEST(ResolveColumnLayoutsTest, RefusesWhatItDoesNotSupport) {
  ExpectUnsupported({Root(1), Leaf("t", PhysicalType::kInt96, Repetition::kOptional)},
                    "column t: unsupported physical type INT96");
  ExpectUnsupported({Root(1), Leaf("f", PhysicalType::kFixedLenByteArray, Repetition::kOptional)},
                    "column f: unsupported physical type FIXED_LEN_BYTE_ARRAY");
  ExpectUnsupported({Root(1), Group("m", Repetition::kOptional, 1, ConvertedType::kMap),
                     Group("key_value", Repetition::kRepeated, 2),
                     Leaf("key", PhysicalType::kByteArray, Repetition::kRequired),
                     Leaf("value", PhysicalType::kInt32, Repetition::kOptional)},
                    "column m: unsupported MAP");
  ExpectUnsupported({Root(1), Group("g", Repetition::kOptional, 1),
                     Leaf("x", PhysicalType::kInt32, Repetition::kOptional)},
                    "column g: unsupported nested group");
  ExpectUnsupported(
      {Root(1), Group("l", Repetition::kOptional, 1, ConvertedType::kList),
       Group("list", Repetition::kRepeated, 1), Group("element", Repetition::kOptional, 1),
       Leaf("x", PhysicalType::kInt32, Repetition::kOptional)},
      "column l: unsupported nested group inside a LIST");
}

}  // namespace
}  // namespace trajbench::argoverse2
