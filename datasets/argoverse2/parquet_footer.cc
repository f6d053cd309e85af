#include "datasets/argoverse2/parquet_footer.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

constexpr char kMagic[] = "PAR1";
constexpr size_t kMagicSize = 4;

absl::Status Invalid(const std::string& what) { return absl::DataLossError(what); }

// Checks the schema tree and returns its number of leaves.
absl::StatusOr<size_t> CountLeaves(const std::vector<SchemaElement>& schema) {
  if (schema.empty()) return Invalid("schema: no elements");
  // Children still expected by each open group, innermost last.
  std::vector<int64_t> pending = {schema[0].num_children.value_or(0)};
  if (pending[0] <= 0) return Invalid("schema: the root has no children");
  size_t leaves = 0;
  for (size_t i = 1; i < schema.size(); ++i) {
    while (!pending.empty() && pending.back() == 0) pending.pop_back();
    if (pending.empty()) {
      return Invalid(absl::StrCat("schema[", i, "] (", schema[i].name,
                                  "): more elements than the root's descendants"));
    }
    --pending.back();
    const int32_t children = schema[i].num_children.value_or(0);
    if (children < 0) return Invalid(absl::StrCat("schema[", i, "]: negative num_children"));
    if (children > 0) {
      pending.push_back(children);
    } else {
      if (!schema[i].type.has_value()) {
        return Invalid(absl::StrCat("schema[", i, "] (", schema[i].name, "): leaf without type"));
      }
      ++leaves;
    }
  }
  if (std::any_of(pending.begin(), pending.end(), [](int64_t n) { return n != 0; })) {
    return Invalid("schema: fewer elements than num_children announce");
  }
  return leaves;
}

// Checks the row groups against the leaf count and the byte range [data_begin, data_end).
absl::Status CheckRowGroups(const FileMetaData& meta, size_t leaves, int64_t data_begin,
                            int64_t data_end) {
  if (meta.num_rows < 0) return Invalid(absl::StrCat("negative num_rows ", meta.num_rows));
  int64_t total_rows = 0;
  for (size_t g = 0; g < meta.row_groups.size(); ++g) {
    const RowGroup& group = meta.row_groups[g];
    const std::string where = absl::StrCat("row_groups[", g, "]");
    if (group.num_rows < 0 || group.num_rows > meta.num_rows - total_rows) {
      return Invalid(absl::StrCat(where, ": num_rows ", group.num_rows,
                                  " does not fit the file's num_rows ", meta.num_rows));
    }
    total_rows += group.num_rows;
    if (group.columns.size() != leaves) {
      return Invalid(absl::StrCat(where, ": ", group.columns.size(), " column chunks for ", leaves,
                                  " leaf columns"));
    }
    for (size_t c = 0; c < group.columns.size(); ++c) {
      const ColumnChunk& chunk = group.columns[c];
      const std::string column = absl::StrCat(where, ".columns[", c, "]");
      if (chunk.file_path.has_value()) {
        return absl::UnimplementedError(
            absl::StrCat(column, ": column chunk in another file (", *chunk.file_path, ")"));
      }
      if (!chunk.meta_data.has_value()) {
        return absl::UnimplementedError(absl::StrCat(column, ": no ColumnMetaData (encrypted?)"));
      }
      const ColumnMetaData& cmd = *chunk.meta_data;
      if (cmd.num_values < 0 || cmd.total_compressed_size < 0 || cmd.total_uncompressed_size < 0) {
        return Invalid(absl::StrCat(column, ": negative count or size"));
      }
      // Some writers store dictionary_page_offset = 0 for "no dictionary"; only a positive
      // value can be a dictionary page, which precedes the data pages.
      const int64_t start = cmd.dictionary_page_offset.value_or(0) > 0
                                ? std::min(*cmd.dictionary_page_offset, cmd.data_page_offset)
                                : cmd.data_page_offset;
      if (start < data_begin || start > data_end || cmd.total_compressed_size > data_end - start) {
        return Invalid(absl::StrCat(column, ": byte range [", start, ", +",
                                    cmd.total_compressed_size, ") outside the data area [",
                                    data_begin, ", ", data_end, ")"));
      }
      if (cmd.data_page_offset < start ||
          cmd.data_page_offset >= start + cmd.total_compressed_size) {
        return Invalid(absl::StrCat(column, ": data_page_offset ", cmd.data_page_offset,
                                    " outside the chunk"));
      }
    }
  }
  if (total_rows != meta.num_rows) {
    return Invalid(
        absl::StrCat("row groups hold ", total_rows, " rows, num_rows says ", meta.num_rows));
  }
  return absl::OkStatus();
}

absl::StatusOr<FileMetaData> ParseFooter(std::span<const uint8_t> file) {
  if (file.size() < 2 * kMagicSize + 4) {
    return Invalid(absl::StrCat("file of ", file.size(), " bytes is shorter than the ",
                                2 * kMagicSize + 4, "-byte minimum"));
  }
  if (std::memcmp(file.data(), kMagic, kMagicSize) != 0) {
    return Invalid("offset 0: leading magic is not PAR1");
  }
  const size_t tail = file.size() - kMagicSize;
  if (std::memcmp(file.data() + tail, kMagic, kMagicSize) != 0) {
    return Invalid(absl::StrCat("offset ", tail, ": trailing magic is not PAR1"));
  }
  ByteReader length_reader(file.subspan(tail - 4, 4), tail - 4);
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t length, length_reader.ReadFixed32());
  const size_t max_length = tail - 4 - kMagicSize;
  if (length == 0 || length > max_length) {
    return Invalid(
        absl::StrCat("offset ", tail - 4, ": footer length ", length, " outside 1..", max_length));
  }
  const size_t begin = tail - 4 - length;
  TRAJBENCH_ASSIGN_OR_RETURN(FileMetaData meta,
                             ParseFileMetaData(file.subspan(begin, length), begin));
  TRAJBENCH_ASSIGN_OR_RETURN(const size_t leaves, CountLeaves(meta.schema));
  TRAJBENCH_RETURN_IF_ERROR(CheckRowGroups(meta, leaves, kMagicSize, static_cast<int64_t>(begin)));
  return meta;
}

}  // namespace

absl::StatusOr<FileMetaData> ParseParquetFooter(std::span<const uint8_t> file,
                                                const std::string& file_name) {
  absl::StatusOr<FileMetaData> meta = ParseFooter(file);
  if (!meta.ok()) {
    return absl::Status(meta.status().code(),
                        absl::StrCat(file_name, ": parquet footer: ", meta.status().message()));
  }
  return meta;
}

}  // namespace trajbench::argoverse2
