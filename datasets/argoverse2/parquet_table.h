// A Parquet file decoded whole into memory: every column of a flat schema (REQUIRED / OPTIONAL
// primitive fields) or of a single-level LIST of primitives, all row groups concatenated in file
// order.
//
// Contract:
// - Columns are in schema order and named by their top-level field name.
// - A flat column has one slot per row. A LIST column has one slot per list element; row r holds
//   the slots [list_offsets[r], list_offsets[r + 1]) and row_is_null[r] says whether the list
//   itself is null (a null or empty list has no slots).
// - is_null has one entry per slot; a null slot holds a value-initialised value in `values`.
// - INT64 with converted type UINT_64 keeps its 64 bits in int64_t (read them as uint64_t).
// - Errors (unsupported feature, malformed data) name the source and the column, row group, page
//   and byte offset where they were found; no input reads out of bounds.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TABLE_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TABLE_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

using ColumnValues =
    std::variant<std::vector<bool>, std::vector<int32_t>, std::vector<int64_t>, std::vector<float>,
                 std::vector<double>, std::vector<std::string>>;

struct ParquetColumn {
  std::string name;
  PhysicalType physical_type = PhysicalType::kBoolean;
  std::optional<ConvertedType> converted_type;
  Repetition repetition = Repetition::kRequired;  // of the top-level field
  bool is_list = false;
  std::vector<int64_t> list_offsets;  // LIST columns: num_rows + 1 entries; empty otherwise
  std::vector<bool> row_is_null;      // LIST columns: num_rows entries; empty otherwise
  std::vector<bool> is_null;          // one per slot
  ColumnValues values;                // one per slot
};

struct ParquetTable {
  std::string source;  // the file name (or what the caller named the bytes) for messages
  int64_t num_rows = 0;
  std::vector<ParquetColumn> columns;

  // The column named `name`, or nullptr.
  const ParquetColumn* Find(const std::string& name) const;
};

// Decodes the whole file at `path`.
absl::StatusOr<ParquetTable> ReadParquetFile(const std::string& path);

// Decodes a whole file held in memory; `source` names it in error messages.
absl::StatusOr<ParquetTable> ParseParquet(std::span<const uint8_t> file, const std::string& source);

// Typed views of one flat column, one entry per row (nullopt = null). Each fails with a message
// naming the source and the column when the column is missing, is a LIST or has another type.
// StringColumn: BYTE_ARRAY. DoubleColumn: DOUBLE or FLOAT. Int64Column: INT64 or INT32 (UINT_64
// keeps its bits). BoolColumn: BOOLEAN.
absl::StatusOr<std::vector<std::optional<std::string>>> StringColumn(const ParquetTable& table,
                                                                     const std::string& name);
absl::StatusOr<std::vector<std::optional<double>>> DoubleColumn(const ParquetTable& table,
                                                                const std::string& name);
absl::StatusOr<std::vector<std::optional<int64_t>>> Int64Column(const ParquetTable& table,
                                                                const std::string& name);
absl::StatusOr<std::vector<std::optional<bool>>> BoolColumn(const ParquetTable& table,
                                                            const std::string& name);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_TABLE_H_
