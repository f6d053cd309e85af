#include "datasets/argoverse2/column_layout.h"

#include "absl/strings/str_cat.h"

namespace trajbench::argoverse2 {
namespace {

bool IsGroup(const SchemaElement& element) { return element.num_children.value_or(0) > 0; }

bool IsAnnotated(const SchemaElement& element, ConvertedType converted, LogicalTypeKind logical) {
  return element.converted_type == converted ||
         (element.logical_type.has_value() && element.logical_type->kind == logical);
}

Repetition RepetitionOf(const SchemaElement& element) {
  return element.repetition_type.value_or(Repetition::kRequired);
}

int LevelOf(Repetition repetition) { return repetition == Repetition::kRequired ? 0 : 1; }

absl::Status Unsupported(const std::string& field, const std::string& what) {
  return absl::UnimplementedError(absl::StrCat("column ", field, ": unsupported ", what));
}

absl::Status CheckLeafType(const SchemaElement& leaf, const std::string& field) {
  if (!leaf.type.has_value()) {
    return absl::DataLossError(
        absl::StrCat("column ", field, ": leaf ", leaf.name, " has no type"));
  }
  const PhysicalType type = *leaf.type;
  if (type == PhysicalType::kInt96 || type == PhysicalType::kFixedLenByteArray) {
    return Unsupported(field, absl::StrCat("physical type ", PhysicalTypeName(type)));
  }
  if (type != PhysicalType::kBoolean && type != PhysicalType::kInt32 &&
      type != PhysicalType::kInt64 && type != PhysicalType::kFloat &&
      type != PhysicalType::kDouble && type != PhysicalType::kByteArray) {
    return Unsupported(field, absl::StrCat("physical type ", PhysicalTypeName(type)));
  }
  return absl::OkStatus();
}

ColumnLayout LeafLayout(const SchemaElement& top, const SchemaElement& leaf, std::string path) {
  ColumnLayout layout;
  layout.name = top.name;
  layout.path = std::move(path);
  layout.physical_type = *leaf.type;
  layout.converted_type = leaf.converted_type;
  layout.repetition = RepetitionOf(top);
  return layout;
}

// The list field `top` at schema[index]; its elements follow it. Advances `index` past them.
absl::StatusOr<ColumnLayout> ResolveList(const std::vector<SchemaElement>& schema, size_t& index) {
  const SchemaElement& top = schema[index];
  if (top.num_children != 1 || index + 1 >= schema.size()) {
    return Unsupported(top.name, "LIST group without exactly one child");
  }
  const SchemaElement& repeated = schema[index + 1];
  if (RepetitionOf(repeated) != Repetition::kRepeated) {
    return Unsupported(top.name, "LIST group whose child is not REPEATED");
  }
  const int list_level = LevelOf(RepetitionOf(top));
  if (!IsGroup(repeated)) {
    if (absl::Status status = CheckLeafType(repeated, top.name); !status.ok()) return status;
    ColumnLayout layout = LeafLayout(top, repeated, absl::StrCat(top.name, ".", repeated.name));
    layout.is_list = true;
    layout.list_definition_level = list_level;
    layout.max_definition_level = list_level + 1;
    layout.max_repetition_level = 1;
    index += 2;
    return layout;
  }
  if (repeated.num_children != 1 || index + 2 >= schema.size() || IsGroup(schema[index + 2])) {
    return Unsupported(top.name, "nested group inside a LIST");
  }
  const SchemaElement& element = schema[index + 2];
  if (RepetitionOf(element) == Repetition::kRepeated) {
    return Unsupported(top.name, "nested repeated field inside a LIST");
  }
  if (absl::Status status = CheckLeafType(element, top.name); !status.ok()) return status;
  ColumnLayout layout =
      LeafLayout(top, element, absl::StrCat(top.name, ".", repeated.name, ".", element.name));
  layout.is_list = true;
  layout.list_definition_level = list_level;
  layout.max_definition_level = list_level + 1 + LevelOf(RepetitionOf(element));
  layout.max_repetition_level = 1;
  index += 3;
  return layout;
}

}  // namespace

absl::StatusOr<std::vector<ColumnLayout>> ResolveColumnLayouts(
    const std::vector<SchemaElement>& schema) {
  if (schema.empty() || !IsGroup(schema[0])) {
    return absl::DataLossError("schema: the root has no children");
  }
  std::vector<ColumnLayout> layouts;
  size_t index = 1;
  for (int32_t field = 0; field < *schema[0].num_children; ++field) {
    if (index >= schema.size()) {
      return absl::DataLossError(absl::StrCat("schema: field ", field, " missing"));
    }
    const SchemaElement& top = schema[index];
    if (IsGroup(top)) {
      if (IsAnnotated(top, ConvertedType::kMap, LogicalTypeKind::kMap) ||
          top.converted_type == ConvertedType::kMapKeyValue) {
        return Unsupported(top.name, "MAP");
      }
      if (!IsAnnotated(top, ConvertedType::kList, LogicalTypeKind::kList)) {
        return Unsupported(top.name, "nested group");
      }
      absl::StatusOr<ColumnLayout> layout = ResolveList(schema, index);
      if (!layout.ok()) return layout.status();
      layouts.push_back(*std::move(layout));
      continue;
    }
    if (absl::Status status = CheckLeafType(top, top.name); !status.ok()) return status;
    ColumnLayout layout = LeafLayout(top, top, top.name);
    if (layout.repetition == Repetition::kRepeated) {
      layout.is_list = true;
      layout.list_definition_level = 0;
      layout.max_definition_level = 1;
      layout.max_repetition_level = 1;
    } else {
      layout.max_definition_level = LevelOf(layout.repetition);
    }
    layouts.push_back(std::move(layout));
    ++index;
  }
  if (index != schema.size()) {
    return absl::DataLossError(
        absl::StrCat("schema: ", schema.size() - index, " elements after the root's fields"));
  }
  return layouts;
}

}  // namespace trajbench::argoverse2
