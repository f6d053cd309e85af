#include "datasets/argoverse2/parquet_table.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "datasets/argoverse2/column_chunk_pages.h"
#include "datasets/argoverse2/column_decoder.h"
#include "datasets/argoverse2/column_layout.h"
#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/page_payload.h"
#include "datasets/argoverse2/parquet_footer.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::Status Prefixed(const absl::Status& status, const std::string& context) {
  return absl::Status(status.code(), absl::StrCat(context, ": ", status.message()));
}

// Decodes the chunk of `layout` in one row group into `decoder`.
absl::Status DecodeChunk(std::span<const uint8_t> file, const ColumnLayout& layout,
                         const ColumnMetaData& meta, int64_t num_rows, ColumnDecoder& decoder) {
  if (meta.type != layout.physical_type) {
    return absl::DataLossError(absl::StrCat("chunk type ", PhysicalTypeName(meta.type),
                                            ", the schema says ",
                                            PhysicalTypeName(layout.physical_type)));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<PageLocation> pages,
                             ListColumnChunkPages(file, meta));
  TRAJBENCH_RETURN_IF_ERROR(decoder.BeginChunk(num_rows, meta.num_values));
  for (size_t p = 0; p < pages.size(); ++p) {
    const PageLocation& page = pages[p];
    if (page.header.type == PageType::kIndexPage) continue;
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadUncompressedPage(file, meta.codec, page);
    absl::Status status =
        bytes.ok() ? decoder.AddPage(page.header, *bytes, page.payload_offset) : bytes.status();
    if (!status.ok()) {
      return Prefixed(status, absl::StrCat("page ", p, " (", PageTypeName(page.header.type),
                                           ", header at offset ", page.header_offset, ")"));
    }
  }
  return decoder.EndChunk();
}

template <typename T>
absl::StatusOr<const std::vector<T>*> FlatValues(const ParquetTable& table, const std::string& name,
                                                 const char* wanted) {
  const ParquetColumn* column = table.Find(name);
  if (column == nullptr) {
    return absl::NotFoundError(absl::StrCat(table.source, ": no column ", name));
  }
  if (column->is_list) {
    return absl::InvalidArgumentError(
        absl::StrCat(table.source, ": column ", name, " is a LIST, not a flat ", wanted));
  }
  const auto* values = std::get_if<std::vector<T>>(&column->values);
  if (values == nullptr) {
    return absl::InvalidArgumentError(absl::StrCat(table.source, ": column ", name, " is ",
                                                   PhysicalTypeName(column->physical_type),
                                                   ", not ", wanted));
  }
  return values;
}

template <typename Out, typename T>
std::vector<std::optional<Out>> WithNulls(const std::vector<T>& values,
                                          const std::vector<bool>& is_null) {
  std::vector<std::optional<Out>> out;
  out.reserve(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    if (is_null[i]) {
      out.emplace_back();
    } else {
      out.emplace_back(static_cast<Out>(values[i]));
    }
  }
  return out;
}

}  // namespace

const ParquetColumn* ParquetTable::Find(const std::string& name) const {
  for (const ParquetColumn& column : columns) {
    if (column.name == name) return &column;
  }
  return nullptr;
}

absl::StatusOr<ParquetTable> ParseParquet(std::span<const uint8_t> file,
                                          const std::string& source) {
  TRAJBENCH_ASSIGN_OR_RETURN(const FileMetaData meta, ParseParquetFooter(file, source));
  absl::StatusOr<std::vector<ColumnLayout>> layouts = ResolveColumnLayouts(meta.schema);
  if (!layouts.ok()) return Prefixed(layouts.status(), source);
  std::vector<ColumnDecoder> decoders;
  decoders.reserve(layouts->size());
  for (const ColumnLayout& layout : *layouts) decoders.emplace_back(layout);
  for (size_t g = 0; g < meta.row_groups.size(); ++g) {
    const RowGroup& group = meta.row_groups[g];
    if (group.columns.size() != layouts->size()) {
      return absl::DataLossError(absl::StrCat(source, ": row group ", g, " has ",
                                              group.columns.size(), " column chunks for ",
                                              layouts->size(), " columns"));
    }
    for (size_t c = 0; c < layouts->size(); ++c) {
      const ColumnLayout& layout = (*layouts)[c];
      absl::Status status =
          DecodeChunk(file, layout, *group.columns[c].meta_data, group.num_rows, decoders[c]);
      if (!status.ok()) {
        return Prefixed(status, absl::StrCat(source, ": column ", layout.path, ", row group ", g));
      }
    }
  }
  ParquetTable table;
  table.source = source;
  table.num_rows = meta.num_rows;
  table.columns.reserve(decoders.size());
  for (ColumnDecoder& decoder : decoders) table.columns.push_back(std::move(decoder).Finish());
  return table;
}

absl::StatusOr<ParquetTable> ReadParquetFile(const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<uint8_t> bytes, ReadFileBytes(path));
  return ParseParquet(bytes, path);
}

absl::StatusOr<std::vector<std::optional<std::string>>> StringColumn(const ParquetTable& table,
                                                                     const std::string& name) {
  TRAJBENCH_ASSIGN_OR_RETURN(const auto* values,
                             FlatValues<std::string>(table, name, "BYTE_ARRAY"));
  return WithNulls<std::string>(*values, table.Find(name)->is_null);
}

absl::StatusOr<std::vector<std::optional<double>>> DoubleColumn(const ParquetTable& table,
                                                                const std::string& name) {
  const ParquetColumn* column = table.Find(name);
  if (column != nullptr && !column->is_list && column->physical_type == PhysicalType::kFloat) {
    return WithNulls<double>(std::get<std::vector<float>>(column->values), column->is_null);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const auto* values,
                             FlatValues<double>(table, name, "DOUBLE or FLOAT"));
  return WithNulls<double>(*values, column->is_null);
}

absl::StatusOr<std::vector<std::optional<int64_t>>> Int64Column(const ParquetTable& table,
                                                                const std::string& name) {
  const ParquetColumn* column = table.Find(name);
  if (column != nullptr && !column->is_list && column->physical_type == PhysicalType::kInt32) {
    return WithNulls<int64_t>(std::get<std::vector<int32_t>>(column->values), column->is_null);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const auto* values,
                             FlatValues<int64_t>(table, name, "INT64 or INT32"));
  return WithNulls<int64_t>(*values, column->is_null);
}

absl::StatusOr<std::vector<std::optional<bool>>> BoolColumn(const ParquetTable& table,
                                                            const std::string& name) {
  TRAJBENCH_ASSIGN_OR_RETURN(const auto* values, FlatValues<bool>(table, name, "BOOLEAN"));
  return WithNulls<bool>(*values, table.Find(name)->is_null);
}

}  // namespace trajbench::argoverse2
