#include "datasets/argoverse2/column_decoder.h"

#include <algorithm>
#include <string>
#include <type_traits>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/delta_decoder.h"
#include "datasets/argoverse2/dictionary_indices.h"
#include "datasets/argoverse2/level_decoder.h"
#include "datasets/argoverse2/plain_decoder.h"
#include "datasets/argoverse2/rle_hybrid.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

// Capacity reserved up front at most, whatever the metadata announces.
constexpr int64_t kMaxReserve = int64_t{1} << 22;

ColumnValues EmptyValues(PhysicalType type) {
  switch (type) {
    case PhysicalType::kBoolean:
      return std::vector<bool>();
    case PhysicalType::kInt32:
      return std::vector<int32_t>();
    case PhysicalType::kInt64:
      return std::vector<int64_t>();
    case PhysicalType::kFloat:
      return std::vector<float>();
    case PhysicalType::kDouble:
      return std::vector<double>();
    default:
      return std::vector<std::string>();
  }
}

absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<bool>& out) {
  return decoder.ReadBooleans(count, out);
}
absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<int32_t>& out) {
  return decoder.ReadInt32(count, out);
}
absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<int64_t>& out) {
  return decoder.ReadInt64(count, out);
}
absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<float>& out) {
  return decoder.ReadFloat(count, out);
}
absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<double>& out) {
  return decoder.ReadDouble(count, out);
}
absl::Status ReadPlain(PlainDecoder& decoder, size_t count, std::vector<std::string>& out) {
  return decoder.ReadByteArrays(count, out);
}

// RLE-encoded BOOLEAN values: a 4-byte length, then hybrid data of bit width 1.
absl::Status ReadRleBooleans(std::span<const uint8_t> data, uint64_t offset, size_t count,
                             std::vector<uint32_t>& scratch, std::vector<bool>& out) {
  ByteReader reader(data, offset);
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t length, reader.ReadFixed32());
  if (length > reader.remaining()) {
    return absl::DataLossError(absl::StrCat("offset ", offset, ": RLE booleans of ", length,
                                            " bytes, only ", reader.remaining(), " remain"));
  }
  scratch.resize(count);
  RleHybridDecoder decoder(data.subspan(4, length), 1, offset + 4);
  TRAJBENCH_RETURN_IF_ERROR(decoder.Decode(scratch));
  out.reserve(out.size() + count);
  for (const uint32_t bit : scratch) out.push_back(bit != 0);
  return absl::OkStatus();
}

absl::Status UnsupportedEncoding(Encoding encoding, PhysicalType type) {
  return absl::UnimplementedError(absl::StrCat("unsupported encoding ", EncodingName(encoding),
                                               " for ", PhysicalTypeName(type), " values"));
}

}  // namespace

ColumnDecoder::ColumnDecoder(const ColumnLayout& layout)
    : layout_(layout),
      dictionary_(EmptyValues(layout.physical_type)),
      scratch_(EmptyValues(layout.physical_type)) {
  column_.name = layout.name;
  column_.physical_type = layout.physical_type;
  column_.converted_type = layout.converted_type;
  column_.repetition = layout.repetition;
  column_.is_list = layout.is_list;
  column_.values = EmptyValues(layout.physical_type);
}

absl::Status ColumnDecoder::BeginChunk(int64_t num_rows, int64_t num_values) {
  if (num_rows < 0 || num_values < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("chunk of ", num_rows, " rows and ", num_values, " values"));
  }
  chunk_rows_ = num_rows;
  rows_seen_ = 0;
  row_open_ = false;
  has_dictionary_ = false;
  std::visit([](auto& dictionary) { dictionary.clear(); }, dictionary_);
  const size_t hint = static_cast<size_t>(std::min(num_values, kMaxReserve));
  std::visit([&](auto& values) { values.reserve(values.size() + hint); }, column_.values);
  column_.is_null.reserve(column_.is_null.size() + hint);
  if (layout_.is_list) {
    const size_t rows = static_cast<size_t>(std::min(num_rows, kMaxReserve));
    column_.list_offsets.reserve(column_.list_offsets.size() + rows + 1);
    column_.row_is_null.reserve(column_.row_is_null.size() + rows);
  }
  return absl::OkStatus();
}

absl::Status ColumnDecoder::AddPage(const PageHeader& header, std::span<const uint8_t> page,
                                    uint64_t offset) {
  switch (header.type) {
    case PageType::kDictionaryPage:
      return AddDictionaryPage(header, page, offset);
    case PageType::kDataPage:
    case PageType::kDataPageV2:
      return AddDataPage(header, page, offset);
    default:
      return absl::OkStatus();
  }
}

absl::Status ColumnDecoder::AddDictionaryPage(const PageHeader& header,
                                              std::span<const uint8_t> page, uint64_t offset) {
  const DictionaryPageHeader& dict = *header.dictionary_page_header;
  if (dict.encoding != Encoding::kPlain && dict.encoding != Encoding::kPlainDictionary) {
    return absl::UnimplementedError(absl::StrCat(
        "offset ", offset, ": unsupported dictionary page encoding ", EncodingName(dict.encoding)));
  }
  if (dict.num_values < 0 || dict.num_values > kMaxPageValues) {
    return absl::DataLossError(
        absl::StrCat("offset ", offset, ": dictionary page of ", dict.num_values, " values"));
  }
  if (has_dictionary_) {
    return absl::DataLossError(absl::StrCat("offset ", offset, ": second dictionary page"));
  }
  PlainDecoder decoder(page, offset);
  TRAJBENCH_RETURN_IF_ERROR(std::visit(
      [&](auto& dictionary) {
        dictionary.clear();
        return ReadPlain(decoder, static_cast<size_t>(dict.num_values), dictionary);
      },
      dictionary_));
  has_dictionary_ = true;
  return absl::OkStatus();
}

absl::Status ColumnDecoder::AddDataPage(const PageHeader& header, std::span<const uint8_t> page,
                                        uint64_t offset) {
  const bool v2 = header.type == PageType::kDataPageV2;
  const int64_t num_values =
      v2 ? header.data_page_header_v2->num_values : header.data_page_header->num_values;
  const Encoding encoding =
      v2 ? header.data_page_header_v2->encoding : header.data_page_header->encoding;
  if (num_values < 0 || num_values > kMaxPageValues) {
    return absl::DataLossError(
        absl::StrCat("offset ", offset, ": data page of ", num_values, " values"));
  }
  if (!layout_.is_list && num_values > chunk_rows_ - rows_seen_) {
    return absl::DataLossError(absl::StrCat("offset ", offset, ": data page of ", num_values,
                                            " values, but only ", chunk_rows_ - rows_seen_,
                                            " of the row group's ", chunk_rows_, " rows remain"));
  }
  const size_t count = static_cast<size_t>(num_values);
  repetition_levels_.resize(count);
  definition_levels_.resize(count);
  size_t position = 0;
  if (v2) {
    const DataPageHeaderV2& h = *header.data_page_header_v2;
    const size_t repetition_bytes = static_cast<size_t>(h.repetition_levels_byte_length);
    const size_t definition_bytes = static_cast<size_t>(h.definition_levels_byte_length);
    if (repetition_bytes + definition_bytes > page.size()) {
      return absl::DataLossError(absl::StrCat("offset ", offset, ": levels of ",
                                              repetition_bytes + definition_bytes,
                                              " bytes in a page of ", page.size()));
    }
    TRAJBENCH_RETURN_IF_ERROR(DecodeLevelsV2(page.subspan(0, repetition_bytes), offset,
                                             layout_.max_repetition_level, repetition_levels_));
    TRAJBENCH_RETURN_IF_ERROR(DecodeLevelsV2(page.subspan(repetition_bytes, definition_bytes),
                                             offset + repetition_bytes,
                                             layout_.max_definition_level, definition_levels_));
    position = repetition_bytes + definition_bytes;
  } else {
    const DataPageHeader& h = *header.data_page_header;
    TRAJBENCH_ASSIGN_OR_RETURN(const size_t repetition_bytes,
                               DecodeLevelsV1(page, offset, h.repetition_level_encoding,
                                              layout_.max_repetition_level, repetition_levels_));
    TRAJBENCH_ASSIGN_OR_RETURN(
        const size_t definition_bytes,
        DecodeLevelsV1(page.subspan(repetition_bytes), offset + repetition_bytes,
                       h.definition_level_encoding, layout_.max_definition_level,
                       definition_levels_));
    position = repetition_bytes + definition_bytes;
  }
  const uint32_t max_definition = static_cast<uint32_t>(layout_.max_definition_level);
  const size_t present = static_cast<size_t>(
      std::count(definition_levels_.begin(), definition_levels_.end(), max_definition));
  if (v2) {
    const DataPageHeaderV2& h = *header.data_page_header_v2;
    const int64_t rows = layout_.is_list
                             ? std::count(repetition_levels_.begin(), repetition_levels_.end(), 0u)
                             : num_values;
    if (h.num_rows != rows) {
      return absl::DataLossError(absl::StrCat("offset ", offset, ": DATA_PAGE_V2 num_rows ",
                                              h.num_rows, ", the levels hold ", rows, " rows"));
    }
    if (!layout_.is_list && static_cast<size_t>(h.num_nulls) != count - present) {
      return absl::DataLossError(absl::StrCat("offset ", offset, ": DATA_PAGE_V2 num_nulls ",
                                              h.num_nulls, ", the levels hold ", count - present,
                                              " nulls"));
    }
  }
  const std::span<const uint8_t> data = page.subspan(position);
  const uint64_t data_offset = offset + position;
  return std::visit(
      [&](auto& values) -> absl::Status {
        using Vector = std::remove_reference_t<decltype(values)>;
        if (!layout_.is_list && present == count) {
          // No nulls: the values go straight into the column.
          const size_t before = values.size();
          TRAJBENCH_RETURN_IF_ERROR(DecodeValues(encoding, data, data_offset, present, values));
          if (values.size() - before != present) {
            return absl::DataLossError(absl::StrCat("offset ", data_offset, ": decoded ",
                                                    values.size() - before, " values for ", present,
                                                    " levels"));
          }
          column_.is_null.resize(column_.is_null.size() + count, false);
          rows_seen_ += static_cast<int64_t>(count);
          slots_ += count;
          return absl::OkStatus();
        }
        auto& decoded = std::get<Vector>(scratch_);
        decoded.clear();
        TRAJBENCH_RETURN_IF_ERROR(DecodeValues(encoding, data, data_offset, present, decoded));
        if (decoded.size() != present) {
          return absl::DataLossError(absl::StrCat("offset ", data_offset, ": decoded ",
                                                  decoded.size(), " values for ", present,
                                                  " non-null levels"));
        }
        return AppendSlots(decoded, values);
      },
      column_.values);
}

template <typename T>
absl::Status ColumnDecoder::DecodeValues(Encoding encoding, std::span<const uint8_t> data,
                                         uint64_t offset, size_t count, std::vector<T>& out) {
  const PhysicalType type = layout_.physical_type;
  switch (encoding) {
    case Encoding::kPlain: {
      PlainDecoder decoder(data, offset);
      return ReadPlain(decoder, count, out);
    }
    case Encoding::kPlainDictionary:
    case Encoding::kRleDictionary: {
      if (!has_dictionary_) {
        return absl::DataLossError(absl::StrCat("offset ", offset, ": ", EncodingName(encoding),
                                                " page without a dictionary page"));
      }
      const auto& dictionary = std::get<std::vector<T>>(dictionary_);
      indices_.resize(count);
      TRAJBENCH_RETURN_IF_ERROR(DecodeDictionaryIndices(data, offset, dictionary.size(), indices_));
      out.reserve(out.size() + count);
      for (const uint32_t index : indices_) out.push_back(dictionary[index]);
      return absl::OkStatus();
    }
    case Encoding::kRle:
      if constexpr (std::is_same_v<T, bool>) {
        return ReadRleBooleans(data, offset, count, indices_, out);
      }
      return UnsupportedEncoding(encoding, type);
    case Encoding::kDeltaBinaryPacked:
      if constexpr (std::is_same_v<T, int64_t>) {
        return DecodeDeltaBinaryPacked(data, offset, count, out).status();
      } else if constexpr (std::is_same_v<T, int32_t>) {
        std::vector<int64_t> wide;
        TRAJBENCH_RETURN_IF_ERROR(DecodeDeltaBinaryPacked(data, offset, count, wide).status());
        out.reserve(out.size() + count);
        for (const int64_t value : wide) {
          out.push_back(static_cast<int32_t>(static_cast<uint32_t>(value)));
        }
        return absl::OkStatus();
      }
      return UnsupportedEncoding(encoding, type);
    case Encoding::kDeltaLengthByteArray:
      if constexpr (std::is_same_v<T, std::string>) {
        return DecodeDeltaLengthByteArray(data, offset, count, out).status();
      }
      return UnsupportedEncoding(encoding, type);
    case Encoding::kDeltaByteArray:
      if constexpr (std::is_same_v<T, std::string>) {
        return DecodeDeltaByteArray(data, offset, count, out).status();
      }
      return UnsupportedEncoding(encoding, type);
    default:
      return UnsupportedEncoding(encoding, type);
  }
}

template <typename T>
absl::Status ColumnDecoder::AppendSlots(std::vector<T>& decoded, std::vector<T>& values) {
  const size_t count = definition_levels_.size();
  const uint32_t max_definition = static_cast<uint32_t>(layout_.max_definition_level);
  size_t next = 0;
  if (!layout_.is_list) {
    for (const uint32_t level : definition_levels_) {
      if (level == max_definition) {
        values.push_back(std::move(decoded[next++]));
        column_.is_null.push_back(false);
      } else {
        values.emplace_back();
        column_.is_null.push_back(true);
      }
    }
    rows_seen_ += static_cast<int64_t>(count);
    slots_ += count;
    return absl::OkStatus();
  }
  const uint32_t list_level = static_cast<uint32_t>(layout_.list_definition_level);
  for (size_t i = 0; i < count; ++i) {
    const uint32_t definition = definition_levels_[i];
    if (repetition_levels_[i] == 0) {
      if (rows_seen_ == chunk_rows_) {
        return absl::DataLossError(
            absl::StrCat("level ", i, " starts a row beyond the row group's ", chunk_rows_));
      }
      ++rows_seen_;
      row_open_ = true;
      column_.list_offsets.push_back(static_cast<int64_t>(slots_));
      column_.row_is_null.push_back(definition < list_level);
    } else if (!row_open_) {
      return absl::DataLossError(
          absl::StrCat("level ", i, ": repetition level 1 before any row of the chunk"));
    } else if (definition <= list_level) {
      return absl::DataLossError(absl::StrCat("level ", i, ": repetition level 1 with definition ",
                                              "level ", definition, " (no element)"));
    }
    if (definition <= list_level) continue;
    if (definition == max_definition) {
      values.push_back(std::move(decoded[next++]));
      column_.is_null.push_back(false);
    } else {
      values.emplace_back();
      column_.is_null.push_back(true);
    }
    ++slots_;
  }
  return absl::OkStatus();
}

absl::Status ColumnDecoder::EndChunk() {
  if (rows_seen_ != chunk_rows_) {
    return absl::DataLossError(
        absl::StrCat("the pages hold ", rows_seen_, " rows, the row group has ", chunk_rows_));
  }
  return absl::OkStatus();
}

ParquetColumn ColumnDecoder::Finish() && {
  if (layout_.is_list) column_.list_offsets.push_back(static_cast<int64_t>(slots_));
  return std::move(column_);
}

}  // namespace trajbench::argoverse2
