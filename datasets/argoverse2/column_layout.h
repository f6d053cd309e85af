// How each leaf column of a Parquet schema maps to a table column, and its level structure.
//
// ResolveColumnLayouts walks the schema (depth-first, the root first, as in FileMetaData) and
// returns one layout per leaf, in leaf order (the order of a row group's column chunks). Each
// top-level field must be one of
// - a REQUIRED or OPTIONAL primitive (a flat column);
// - a REPEATED primitive (a list of required elements);
// - a group annotated LIST holding one REPEATED child that is either a primitive (two-level list)
//   or a group with one non-repeated primitive child (the standard three-level list).
// Anything else is refused with an "unsupported ..." error naming the field: other groups, MAP,
// INT96 and FIXED_LEN_BYTE_ARRAY leaves. The root's name is not used.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_LAYOUT_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_LAYOUT_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_metadata.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

struct ColumnLayout {
  std::string name;  // the top-level field's name
  std::string path;  // the leaf's dotted path, for messages
  PhysicalType physical_type = PhysicalType::kBoolean;
  std::optional<ConvertedType> converted_type;    // of the leaf
  Repetition repetition = Repetition::kRequired;  // of the top-level field
  bool is_list = false;
  int max_definition_level = 0;
  int max_repetition_level = 0;  // 0, or 1 for a list
  // Lists only: a definition level below this means the list is null, equal to it means an empty
  // list; above it, an element (null when below max_definition_level).
  int list_definition_level = 0;
};

absl::StatusOr<std::vector<ColumnLayout>> ResolveColumnLayouts(
    const std::vector<SchemaElement>& schema);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_COLUMN_LAYOUT_H_
