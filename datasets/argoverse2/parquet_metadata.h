// Parquet FileMetaData (the footer's Thrift struct) as far as this reader uses it, and its parser.
//
// ParseFileMetaData decodes the compact-protocol bytes of a FileMetaData; `base_offset` is the file
// offset of bytes[0] and appears in every error, together with the path of the failing field
// ("FileMetaData.row_groups[1].columns[3].meta_data.codec"). Required fields of the specification
// must be present; unknown fields are skipped; enumerations are kept as read except the physical
// type and repetition, which must be known values. Only the thrift level is checked here: how the
// metadata fits the file is ParseParquetFooter's business.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_METADATA_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_METADATA_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

struct LogicalType {
  LogicalTypeKind kind = LogicalTypeKind::kString;
  // Only for kind kInteger.
  int8_t integer_bit_width = 0;
  bool integer_is_signed = false;
};

struct SchemaElement {
  std::string name;
  std::optional<PhysicalType> type;  // absent on group nodes
  std::optional<int32_t> type_length;
  std::optional<Repetition> repetition_type;  // absent on the root
  std::optional<int32_t> num_children;        // present on group nodes
  std::optional<ConvertedType> converted_type;
  std::optional<LogicalType> logical_type;
};

struct ColumnMetaData {
  PhysicalType type = PhysicalType::kBoolean;
  std::vector<Encoding> encodings;
  std::vector<std::string> path_in_schema;
  CompressionCodec codec = CompressionCodec::kUncompressed;
  int64_t num_values = 0;
  int64_t total_uncompressed_size = 0;
  int64_t total_compressed_size = 0;
  int64_t data_page_offset = 0;
  std::optional<int64_t> dictionary_page_offset;
};

struct ColumnChunk {
  std::optional<std::string> file_path;  // set only when the chunk lives in another file
  int64_t file_offset = 0;
  std::optional<ColumnMetaData> meta_data;
};

struct RowGroup {
  std::vector<ColumnChunk> columns;
  int64_t total_byte_size = 0;
  int64_t num_rows = 0;
};

struct KeyValue {
  std::string key;
  std::optional<std::string> value;
};

struct FileMetaData {
  int32_t version = 0;
  std::vector<SchemaElement> schema;  // depth-first, the root first
  int64_t num_rows = 0;
  std::vector<RowGroup> row_groups;
  std::vector<KeyValue> key_value_metadata;
  std::optional<std::string> created_by;
};

absl::StatusOr<FileMetaData> ParseFileMetaData(std::span<const uint8_t> bytes,
                                               uint64_t base_offset);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_METADATA_H_
