#include "datasets/argoverse2/parquet_writer.h"

#include <snappy.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <set>
#include <span>
#include <type_traits>
#include <utility>
#include <variant>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/thrift_compact_writer.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

constexpr uint8_t kMagic[4] = {'P', 'A', 'R', '1'};

std::string SourceName(const ParquetTable& table) {
  return table.source.empty() ? std::string("<unnamed table>") : table.source;
}

absl::Status ColumnError(const ParquetTable& table, const ParquetColumn& column,
                         const std::string& what) {
  return absl::InvalidArgumentError(
      absl::StrCat(SourceName(table), ": column '", column.name, "': ", what));
}

// The index of the ColumnValues alternative that holds `type`, or nullopt when it is not written.
std::optional<size_t> ValuesIndexFor(PhysicalType type) {
  switch (type) {
    case PhysicalType::kBoolean:
      return 0;
    case PhysicalType::kInt32:
      return 1;
    case PhysicalType::kInt64:
      return 2;
    case PhysicalType::kFloat:
      return 3;
    case PhysicalType::kDouble:
      return 4;
    case PhysicalType::kByteArray:
      return 5;
    default:
      return std::nullopt;
  }
}

size_t SlotCount(const ColumnValues& values) {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

bool AnyTrue(const std::vector<bool>& flags) {
  for (const bool flag : flags) {
    if (flag) return true;
  }
  return false;
}

absl::Status ValidateListShape(const ParquetTable& table, const ParquetColumn& column,
                               size_t slots) {
  const size_t rows = static_cast<size_t>(table.num_rows);
  if (column.list_offsets.size() != rows + 1) {
    return ColumnError(table, column,
                       absl::StrCat(column.list_offsets.size(), " list_offsets for ", rows,
                                    " rows (want num_rows + 1)"));
  }
  if (column.row_is_null.size() != rows) {
    return ColumnError(
        table, column,
        absl::StrCat(column.row_is_null.size(), " row_is_null entries for ", rows, " rows"));
  }
  if (column.list_offsets.front() != 0) {
    return ColumnError(table, column,
                       absl::StrCat("list_offsets[0] is ", column.list_offsets.front(), ", not 0"));
  }
  for (size_t r = 0; r < rows; ++r) {
    const int64_t begin = column.list_offsets[r];
    const int64_t end = column.list_offsets[r + 1];
    if (end < begin) {
      return ColumnError(table, column,
                         absl::StrCat("list_offsets decrease at row ", r, ": ", begin, " > ", end));
    }
    if (column.row_is_null[r] && end != begin) {
      return ColumnError(table, column,
                         absl::StrCat("row ", r, ": a null list with ", end - begin, " slots"));
    }
  }
  if (column.list_offsets.back() != static_cast<int64_t>(slots)) {
    return ColumnError(table, column,
                       absl::StrCat("list_offsets end at ", column.list_offsets.back(), " but ",
                                    slots, " slots are present"));
  }
  if (column.repetition == Repetition::kRequired && AnyTrue(column.row_is_null)) {
    return ColumnError(table, column, "a REQUIRED LIST with a null row");
  }
  return absl::OkStatus();
}

absl::Status ValidateColumn(const ParquetTable& table, const ParquetColumn& column) {
  if (column.name.empty()) return ColumnError(table, column, "empty column name");
  const std::optional<size_t> index = ValuesIndexFor(column.physical_type);
  if (!index.has_value()) {
    return ColumnError(table, column,
                       absl::StrCat("physical type ", PhysicalTypeName(column.physical_type),
                                    " is not supported by the writer"));
  }
  if (column.values.index() != *index) {
    return ColumnError(table, column,
                       absl::StrCat("values do not hold the type of physical type ",
                                    PhysicalTypeName(column.physical_type)));
  }
  if (column.repetition != Repetition::kRequired && column.repetition != Repetition::kOptional) {
    return ColumnError(table, column,
                       absl::StrCat("top-level repetition ", RepetitionName(column.repetition),
                                    " is not supported (use is_list)"));
  }
  const size_t slots = SlotCount(column.values);
  if (column.is_null.size() != slots) {
    return ColumnError(
        table, column,
        absl::StrCat(column.is_null.size(), " is_null entries for ", slots, " values"));
  }
  if (column.is_list) return ValidateListShape(table, column, slots);
  if (slots != static_cast<size_t>(table.num_rows)) {
    return ColumnError(table, column, absl::StrCat(slots, " values for ", table.num_rows, " rows"));
  }
  if (!column.list_offsets.empty() || !column.row_is_null.empty()) {
    return ColumnError(table, column, "a flat column with list_offsets or row_is_null");
  }
  if (column.repetition == Repetition::kRequired && AnyTrue(column.is_null)) {
    return ColumnError(table, column, "a REQUIRED column with a null");
  }
  return absl::OkStatus();
}

absl::Status ValidateTable(const ParquetTable& table) {
  if (table.num_rows < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat(SourceName(table), ": negative num_rows ", table.num_rows));
  }
  if (table.columns.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat(SourceName(table), ": a table without columns (Parquet needs one)"));
  }
  std::set<std::string> names;
  for (const ParquetColumn& column : table.columns) {
    TRAJBENCH_RETURN_IF_ERROR(ValidateColumn(table, column));
    if (!names.insert(column.name).second) {
      return ColumnError(table, column, "duplicate column name");
    }
  }
  return absl::OkStatus();
}

// Repetition and definition levels of one column chunk, one entry per value slot of the page
// (a null or empty list takes one entry without a value).
struct Levels {
  uint32_t max_repetition = 0;
  uint32_t max_definition = 0;
  std::vector<uint32_t> repetition;
  std::vector<uint32_t> definition;
  size_t num_values = 0;
};

Levels ComputeLevels(const ParquetColumn& column, int64_t num_rows) {
  Levels levels;
  const uint32_t top = column.repetition == Repetition::kOptional ? 1 : 0;
  if (!column.is_list) {
    levels.max_definition = top;
    levels.num_values = column.is_null.size();
    if (top == 1) {
      for (const bool null : column.is_null) levels.definition.push_back(null ? 0 : 1);
    }
    return levels;
  }
  // <top> group (LIST) { repeated group list { optional element } }.
  levels.max_repetition = 1;
  levels.max_definition = top + 2;
  for (int64_t r = 0; r < num_rows; ++r) {
    const size_t row = static_cast<size_t>(r);
    const int64_t begin = column.list_offsets[row];
    const int64_t end = column.list_offsets[row + 1];
    if (begin == end) {
      levels.repetition.push_back(0);
      levels.definition.push_back(column.row_is_null[row] ? 0 : top);
      continue;
    }
    for (int64_t slot = begin; slot < end; ++slot) {
      levels.repetition.push_back(slot == begin ? 0 : 1);
      levels.definition.push_back(column.is_null[static_cast<size_t>(slot)] ? top + 1 : top + 2);
    }
  }
  levels.num_values = levels.definition.size();
  return levels;
}

int BitWidth(uint32_t max_value) { return std::bit_width(max_value); }

// Bit-packs `values` (a multiple of 8 of them) as one run of the hybrid encoding.
void AppendBitPackedRun(std::span<const uint32_t> values, int bit_width,
                        std::vector<uint8_t>& out) {
  AppendUleb128((uint64_t{values.size() / 8} << 1) | 1, out);
  uint64_t buffer = 0;
  int buffered_bits = 0;
  for (const uint32_t value : values) {
    buffer |= uint64_t{value} << buffered_bits;
    buffered_bits += bit_width;
    while (buffered_bits >= 8) {
      out.push_back(static_cast<uint8_t>(buffer));
      buffer >>= 8;
      buffered_bits -= 8;
    }
  }
}

void AppendRleRun(uint32_t value, size_t count, int bit_width, std::vector<uint8_t>& out) {
  AppendUleb128(uint64_t{count} << 1, out);
  for (int byte = 0; byte < (bit_width + 7) / 8; ++byte) {
    out.push_back(static_cast<uint8_t>(value >> (8 * byte)));
  }
}

// RLE / bit-packed hybrid: at every group boundary a run of at least 8 equal values becomes an RLE
// run, anything else a group of 8 bit-packed values (the last group padded with zeros, which the
// reader never takes because it knows the value count).
void AppendRleHybrid(std::span<const uint32_t> values, int bit_width, std::vector<uint8_t>& out) {
  std::vector<uint32_t> pending;
  size_t i = 0;
  while (i < values.size()) {
    size_t run = 1;
    while (i + run < values.size() && values[i + run] == values[i]) ++run;
    if (run >= 8) {
      if (!pending.empty()) AppendBitPackedRun(pending, bit_width, out);
      pending.clear();
      AppendRleRun(values[i], run, bit_width, out);
      i += run;
      continue;
    }
    for (size_t k = 0; k < 8; ++k) pending.push_back(i + k < values.size() ? values[i + k] : 0);
    i += 8;
  }
  if (!pending.empty()) AppendBitPackedRun(pending, bit_width, out);
}

void AppendFixed32(uint32_t value, std::vector<uint8_t>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

void AppendFixed64(uint64_t value, std::vector<uint8_t>& out) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(value >> (8 * i)));
}

// Levels with their 4-byte little-endian length prefix, as DATA_PAGE v1 stores them.
void AppendLevels(std::span<const uint32_t> levels, uint32_t max_level, std::vector<uint8_t>& out) {
  const size_t length_at = out.size();
  AppendFixed32(0, out);
  AppendRleHybrid(levels, BitWidth(max_level), out);
  const uint32_t length = static_cast<uint32_t>(out.size() - length_at - 4);
  for (int i = 0; i < 4; ++i) out[length_at + i] = static_cast<uint8_t>(length >> (8 * i));
}

// PLAIN encoding of the non-null slots.
void AppendPlainValues(const ParquetColumn& column, std::vector<uint8_t>& out) {
  std::visit(
      [&](const auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          uint8_t byte = 0;
          int bits = 0;
          for (size_t i = 0; i < values.size(); ++i) {
            if (column.is_null[i]) continue;
            if (values[i]) byte |= static_cast<uint8_t>(1 << bits);
            if (++bits == 8) {
              out.push_back(byte);
              byte = 0;
              bits = 0;
            }
          }
          if (bits > 0) out.push_back(byte);
        } else {
          for (size_t i = 0; i < values.size(); ++i) {
            if (column.is_null[i]) continue;
            if constexpr (std::is_same_v<T, std::string>) {
              AppendFixed32(static_cast<uint32_t>(values[i].size()), out);
              out.insert(out.end(), values[i].begin(), values[i].end());
            } else if constexpr (sizeof(T) == 4) {
              AppendFixed32(std::bit_cast<uint32_t>(values[i]), out);
            } else {
              AppendFixed64(std::bit_cast<uint64_t>(values[i]), out);
            }
          }
        }
      },
      column.values);
}

// The codec is UNCOMPRESSED or SNAPPY (EncodeParquet checks it first).
std::vector<uint8_t> Compress(CompressionCodec codec, const std::vector<uint8_t>& payload) {
  if (codec == CompressionCodec::kUncompressed) return payload;
  std::string compressed;
  snappy::Compress(reinterpret_cast<const char*>(payload.data()), payload.size(), &compressed);
  return std::vector<uint8_t>(compressed.begin(), compressed.end());
}

bool FitsInt32(size_t value) {
  return value <= static_cast<size_t>(std::numeric_limits<int32_t>::max());
}

// What the footer records about one written column chunk.
struct ChunkRecord {
  int64_t data_page_offset = 0;
  int64_t num_values = 0;
  int64_t uncompressed_size = 0;  // page header included
  int64_t compressed_size = 0;    // page header included
  bool has_levels = false;
};

absl::StatusOr<ChunkRecord> AppendColumnChunk(const ParquetTable& table,
                                              const ParquetColumn& column, CompressionCodec codec,
                                              std::vector<uint8_t>& file) {
  const Levels levels = ComputeLevels(column, table.num_rows);
  std::vector<uint8_t> payload;
  if (levels.max_repetition > 0) AppendLevels(levels.repetition, levels.max_repetition, payload);
  if (levels.max_definition > 0) AppendLevels(levels.definition, levels.max_definition, payload);
  AppendPlainValues(column, payload);
  const std::vector<uint8_t> compressed = Compress(codec, payload);
  if (!FitsInt32(payload.size()) || !FitsInt32(compressed.size()) ||
      !FitsInt32(levels.num_values)) {
    return ColumnError(table, column,
                       absl::StrCat("page of ", payload.size(), " bytes and ", levels.num_values,
                                    " values exceeds the 32-bit page header fields"));
  }

  CompactEncoder header;
  header.BeginStruct();
  header.WriteI32Field(1, static_cast<int32_t>(PageType::kDataPage));
  header.WriteI32Field(2, static_cast<int32_t>(payload.size()));
  header.WriteI32Field(3, static_cast<int32_t>(compressed.size()));
  header.BeginStructField(5);
  header.WriteI32Field(1, static_cast<int32_t>(levels.num_values));
  header.WriteI32Field(2, static_cast<int32_t>(Encoding::kPlain));
  header.WriteI32Field(3, static_cast<int32_t>(Encoding::kRle));
  header.WriteI32Field(4, static_cast<int32_t>(Encoding::kRle));
  header.EndStruct();
  header.EndStruct();
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<uint8_t> header_bytes, header.Finish());

  ChunkRecord record;
  record.data_page_offset = static_cast<int64_t>(file.size());
  record.num_values = static_cast<int64_t>(levels.num_values);
  record.uncompressed_size = static_cast<int64_t>(header_bytes.size() + payload.size());
  record.compressed_size = static_cast<int64_t>(header_bytes.size() + compressed.size());
  record.has_levels = levels.max_definition > 0;
  file.insert(file.end(), header_bytes.begin(), header_bytes.end());
  file.insert(file.end(), compressed.begin(), compressed.end());
  return record;
}

struct SchemaNode {
  std::string name;
  std::optional<PhysicalType> type = std::nullopt;
  std::optional<Repetition> repetition = std::nullopt;
  std::optional<int32_t> num_children = std::nullopt;
  std::optional<ConvertedType> converted_type = std::nullopt;
};

// The schema elements of one column, depth-first, and its leaf's path.
void AppendColumnSchema(const ParquetColumn& column, std::vector<SchemaNode>& schema,
                        std::vector<std::string>& path) {
  if (!column.is_list) {
    schema.push_back({.name = column.name,
                      .type = column.physical_type,
                      .repetition = column.repetition,
                      .converted_type = column.converted_type});
    path = {column.name};
    return;
  }
  schema.push_back({.name = column.name,
                    .repetition = column.repetition,
                    .num_children = 1,
                    .converted_type = ConvertedType::kList});
  schema.push_back({.name = "list", .repetition = Repetition::kRepeated, .num_children = 1});
  schema.push_back({.name = "element",
                    .type = column.physical_type,
                    .repetition = Repetition::kOptional,
                    .converted_type = column.converted_type});
  path = {column.name, "list", "element"};
}

void WriteSchemaElement(const SchemaNode& node, CompactEncoder& out) {
  out.BeginStruct();
  if (node.type.has_value()) out.WriteI32Field(1, static_cast<int32_t>(*node.type));
  if (node.repetition.has_value()) out.WriteI32Field(3, static_cast<int32_t>(*node.repetition));
  out.WriteStringField(4, node.name);
  if (node.num_children.has_value()) out.WriteI32Field(5, *node.num_children);
  if (node.converted_type.has_value()) {
    out.WriteI32Field(6, static_cast<int32_t>(*node.converted_type));
  }
  out.EndStruct();
}

void WriteColumnChunk(const ParquetColumn& column, const std::vector<std::string>& path,
                      const ChunkRecord& record, CompressionCodec codec, CompactEncoder& out) {
  out.BeginStruct();
  out.WriteI64Field(2, record.data_page_offset);
  out.BeginStructField(3);
  out.WriteI32Field(1, static_cast<int32_t>(column.physical_type));
  out.BeginListField(2, CompactType::kI32, record.has_levels ? 2 : 1);
  out.WriteI32(static_cast<int32_t>(Encoding::kPlain));
  if (record.has_levels) out.WriteI32(static_cast<int32_t>(Encoding::kRle));
  out.BeginListField(3, CompactType::kBinary, static_cast<uint32_t>(path.size()));
  for (const std::string& part : path) out.WriteString(part);
  out.WriteI32Field(4, static_cast<int32_t>(codec));
  out.WriteI64Field(5, record.num_values);
  out.WriteI64Field(6, record.uncompressed_size);
  out.WriteI64Field(7, record.compressed_size);
  out.WriteI64Field(9, record.data_page_offset);
  out.EndStruct();
  out.EndStruct();
}

template <typename Stored, typename Row>
ParquetColumn MakeFlatColumn(std::string name, const std::vector<std::optional<Row>>& rows,
                             bool required, PhysicalType type,
                             std::optional<ConvertedType> converted_type) {
  ParquetColumn column;
  column.name = std::move(name);
  column.physical_type = type;
  column.converted_type = converted_type;
  column.repetition = required ? Repetition::kRequired : Repetition::kOptional;
  std::vector<Stored> values;
  values.reserve(rows.size());
  for (const std::optional<Row>& row : rows) {
    column.is_null.push_back(!row.has_value());
    values.push_back(row.has_value() ? static_cast<Stored>(*row) : Stored{});
  }
  column.values = std::move(values);
  return column;
}

}  // namespace

absl::StatusOr<std::vector<uint8_t>> EncodeParquet(const ParquetTable& table,
                                                   const ParquetWriteOptions& options) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateTable(table));
  if (options.codec != CompressionCodec::kUncompressed &&
      options.codec != CompressionCodec::kSnappy) {
    return absl::InvalidArgumentError(absl::StrCat(SourceName(table), ": codec ",
                                                   CompressionCodecName(options.codec),
                                                   " is not supported by the writer"));
  }
  std::vector<uint8_t> file(std::begin(kMagic), std::end(kMagic));
  std::vector<SchemaNode> schema = {
      {.name = "schema", .num_children = static_cast<int32_t>(table.columns.size())}};
  std::vector<std::vector<std::string>> paths(table.columns.size());
  std::vector<ChunkRecord> records;
  int64_t total_byte_size = 0;
  for (size_t c = 0; c < table.columns.size(); ++c) {
    const ParquetColumn& column = table.columns[c];
    AppendColumnSchema(column, schema, paths[c]);
    TRAJBENCH_ASSIGN_OR_RETURN(ChunkRecord record,
                               AppendColumnChunk(table, column, options.codec, file));
    total_byte_size += record.uncompressed_size;
    records.push_back(record);
  }

  CompactEncoder meta;
  meta.BeginStruct();
  meta.WriteI32Field(1, 1);
  meta.BeginListField(2, CompactType::kStruct, static_cast<uint32_t>(schema.size()));
  for (const SchemaNode& node : schema) WriteSchemaElement(node, meta);
  meta.WriteI64Field(3, table.num_rows);
  meta.BeginListField(4, CompactType::kStruct, 1);
  meta.BeginStruct();
  meta.BeginListField(1, CompactType::kStruct, static_cast<uint32_t>(records.size()));
  for (size_t c = 0; c < records.size(); ++c) {
    WriteColumnChunk(table.columns[c], paths[c], records[c], options.codec, meta);
  }
  meta.WriteI64Field(2, total_byte_size);
  meta.WriteI64Field(3, table.num_rows);
  meta.EndStruct();
  meta.WriteStringField(6, options.created_by);
  meta.EndStruct();
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<uint8_t> footer, meta.Finish());
  if (!FitsInt32(footer.size())) {
    return absl::InvalidArgumentError(absl::StrCat(SourceName(table), ": FileMetaData of ",
                                                   footer.size(), " bytes exceeds 32 bits"));
  }
  file.insert(file.end(), footer.begin(), footer.end());
  AppendFixed32(static_cast<uint32_t>(footer.size()), file);
  file.insert(file.end(), std::begin(kMagic), std::end(kMagic));
  return file;
}

absl::Status WriteParquetFile(const ParquetTable& table, const std::string& path,
                              const ParquetWriteOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes, EncodeParquet(table, options));
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (file == nullptr) {
    return absl::UnavailableError(
        absl::StrCat(path, ": cannot open for writing: ", std::strerror(errno)));
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
    return absl::DataLossError(absl::StrCat(path, ": write failed: ", std::strerror(errno)));
  }
  if (std::fclose(file.release()) != 0) {
    return absl::DataLossError(absl::StrCat(path, ": close failed: ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

ParquetColumn MakeStringColumn(std::string name, std::vector<std::optional<std::string>> rows,
                               bool required) {
  return MakeFlatColumn<std::string>(std::move(name), rows, required, PhysicalType::kByteArray,
                                     ConvertedType::kUtf8);
}

ParquetColumn MakeDoubleColumn(std::string name, std::vector<std::optional<double>> rows,
                               bool required) {
  return MakeFlatColumn<double>(std::move(name), rows, required, PhysicalType::kDouble,
                                std::nullopt);
}

ParquetColumn MakeInt64Column(std::string name, std::vector<std::optional<int64_t>> rows,
                              bool required) {
  return MakeFlatColumn<int64_t>(std::move(name), rows, required, PhysicalType::kInt64,
                                 std::nullopt);
}

ParquetColumn MakeUint64Column(std::string name, std::vector<std::optional<uint64_t>> rows,
                               bool required) {
  return MakeFlatColumn<int64_t>(std::move(name), rows, required, PhysicalType::kInt64,
                                 ConvertedType::kUint64);
}

ParquetColumn MakeBoolColumn(std::string name, std::vector<std::optional<bool>> rows,
                             bool required) {
  return MakeFlatColumn<bool>(std::move(name), rows, required, PhysicalType::kBoolean,
                              std::nullopt);
}

ParquetColumn MakeDoubleListColumn(std::string name, std::vector<std::vector<double>> rows) {
  ParquetColumn column;
  column.name = std::move(name);
  column.physical_type = PhysicalType::kDouble;
  column.repetition = Repetition::kOptional;
  column.is_list = true;
  std::vector<double> values;
  column.list_offsets.push_back(0);
  for (const std::vector<double>& row : rows) {
    values.insert(values.end(), row.begin(), row.end());
    column.list_offsets.push_back(static_cast<int64_t>(values.size()));
    column.row_is_null.push_back(false);
  }
  column.is_null.assign(values.size(), false);
  column.values = std::move(values);
  return column;
}

}  // namespace trajbench::argoverse2
