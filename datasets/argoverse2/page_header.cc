#include "datasets/argoverse2/page_header.h"

#include <string>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/thrift_compact.h"
#include "datasets/argoverse2/thrift_fields.h"
#include "datasets/argoverse2/thrift_struct.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::StatusOr<Encoding> ReadEncodingField(CompactDecoder& decoder, const FieldHeader& field,
                                           const std::string& context) {
  TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw, ReadI32Field(decoder, field, context));
  return static_cast<Encoding>(raw);
}

absl::Status CheckNonNegative(int64_t value, uint64_t offset, const std::string& context) {
  if (value >= 0) return absl::OkStatus();
  return absl::DataLossError(
      absl::StrCat(context, ": header ending at offset ", offset, ": negative value ", value));
}

absl::StatusOr<DataPageHeader> ReadDataPageHeader(CompactDecoder& decoder) {
  DataPageHeader header;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(header.num_values,
                                       ReadI32Field(decoder, field, "DataPageHeader.num_values"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.encoding, ReadEncodingField(decoder, field, "DataPageHeader.encoding"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.definition_level_encoding,
                ReadEncodingField(decoder, field, "DataPageHeader.definition_level_encoding"));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.repetition_level_encoding,
                ReadEncodingField(decoder, field, "DataPageHeader.repetition_level_encoding"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b11110, decoder.offset(), "DataPageHeader"));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckNonNegative(header.num_values, decoder.offset(), "DataPageHeader.num_values"));
  return header;
}

absl::StatusOr<DictionaryPageHeader> ReadDictionaryPageHeader(CompactDecoder& decoder) {
  DictionaryPageHeader header;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.num_values, ReadI32Field(decoder, field, "DictionaryPageHeader.num_values"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.encoding,
                ReadEncodingField(decoder, field, "DictionaryPageHeader.encoding"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.is_sorted, ReadBoolField(decoder, field, "DictionaryPageHeader.is_sorted"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckRequiredFields(seen, 0b110, decoder.offset(), "DictionaryPageHeader"));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckNonNegative(header.num_values, decoder.offset(), "DictionaryPageHeader.num_values"));
  return header;
}

absl::StatusOr<DataPageHeaderV2> ReadDataPageHeaderV2(CompactDecoder& decoder) {
  DataPageHeaderV2 header;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(header.num_values,
                                       ReadI32Field(decoder, field, "DataPageHeaderV2.num_values"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(header.num_nulls,
                                       ReadI32Field(decoder, field, "DataPageHeaderV2.num_nulls"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(header.num_rows,
                                       ReadI32Field(decoder, field, "DataPageHeaderV2.num_rows"));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.encoding, ReadEncodingField(decoder, field, "DataPageHeaderV2.encoding"));
            return absl::OkStatus();
          }
          case 5: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.definition_levels_byte_length,
                ReadI32Field(decoder, field, "DataPageHeaderV2.definition_levels_byte_length"));
            return absl::OkStatus();
          }
          case 6: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.repetition_levels_byte_length,
                ReadI32Field(decoder, field, "DataPageHeaderV2.repetition_levels_byte_length"));
            return absl::OkStatus();
          }
          case 7: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.is_compressed,
                ReadBoolField(decoder, field, "DataPageHeaderV2.is_compressed"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  const uint64_t end = decoder.offset();
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b1111110, end, "DataPageHeaderV2"));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckNonNegative(header.num_values, end, "DataPageHeaderV2.num_values"));
  TRAJBENCH_RETURN_IF_ERROR(CheckNonNegative(header.num_nulls, end, "DataPageHeaderV2.num_nulls"));
  TRAJBENCH_RETURN_IF_ERROR(CheckNonNegative(header.num_rows, end, "DataPageHeaderV2.num_rows"));
  TRAJBENCH_RETURN_IF_ERROR(CheckNonNegative(header.definition_levels_byte_length, end,
                                             "DataPageHeaderV2.definition_levels_byte_length"));
  TRAJBENCH_RETURN_IF_ERROR(CheckNonNegative(header.repetition_levels_byte_length, end,
                                             "DataPageHeaderV2.repetition_levels_byte_length"));
  if (header.num_nulls > header.num_values) {
    return absl::DataLossError(absl::StrCat("DataPageHeaderV2: header ending at offset ", end,
                                            ": num_nulls ", header.num_nulls, " > num_values ",
                                            header.num_values));
  }
  return header;
}

absl::StatusOr<PageHeader> ReadPageHeader(CompactDecoder& decoder) {
  PageHeader header;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        const uint64_t at = decoder.offset();
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw,
                                       ReadI32Field(decoder, field, "PageHeader.type"));
            header.type = static_cast<PageType>(raw);
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.uncompressed_page_size,
                ReadI32Field(decoder, field, "PageHeader.uncompressed_page_size"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                header.compressed_page_size,
                ReadI32Field(decoder, field, "PageHeader.compressed_page_size"));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_ASSIGN_OR_RETURN(header.crc, ReadI32Field(decoder, field, "PageHeader.crc"));
            return absl::OkStatus();
          }
          case 5: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kStruct, at, "PageHeader.data_page_header"));
            absl::StatusOr<DataPageHeader> sub = ReadDataPageHeader(decoder);
            if (!sub.ok()) return WithContext(sub.status(), "PageHeader.data_page_header");
            header.data_page_header = *sub;
            return absl::OkStatus();
          }
          case 7: {
            TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kStruct, at,
                                                     "PageHeader.dictionary_page_header"));
            absl::StatusOr<DictionaryPageHeader> sub = ReadDictionaryPageHeader(decoder);
            if (!sub.ok()) return WithContext(sub.status(), "PageHeader.dictionary_page_header");
            header.dictionary_page_header = *sub;
            return absl::OkStatus();
          }
          case 8: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kStruct, at, "PageHeader.data_page_header_v2"));
            absl::StatusOr<DataPageHeaderV2> sub = ReadDataPageHeaderV2(decoder);
            if (!sub.ok()) return WithContext(sub.status(), "PageHeader.data_page_header_v2");
            header.data_page_header_v2 = *sub;
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  const uint64_t end = decoder.offset();
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b1110, end, "PageHeader"));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckNonNegative(header.uncompressed_page_size, end, "PageHeader.uncompressed_page_size"));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckNonNegative(header.compressed_page_size, end, "PageHeader.compressed_page_size"));
  const bool has_sub_header =
      (header.type == PageType::kDataPage && header.data_page_header.has_value()) ||
      (header.type == PageType::kDictionaryPage && header.dictionary_page_header.has_value()) ||
      (header.type == PageType::kDataPageV2 && header.data_page_header_v2.has_value()) ||
      header.type == PageType::kIndexPage;
  if (!has_sub_header) {
    return absl::DataLossError(absl::StrCat("PageHeader ending at offset ", end, ": page type ",
                                            PageTypeName(header.type), " without its sub-header"));
  }
  if (header.data_page_header_v2.has_value()) {
    const DataPageHeaderV2& v2 = *header.data_page_header_v2;
    const int64_t levels =
        int64_t{v2.definition_levels_byte_length} + v2.repetition_levels_byte_length;
    if (levels > header.compressed_page_size || levels > header.uncompressed_page_size) {
      return absl::DataLossError(absl::StrCat("PageHeader ending at offset ", end, ": ", levels,
                                              " level bytes exceed the page size"));
    }
  }
  return header;
}

}  // namespace

absl::StatusOr<PageHeader> ParsePageHeader(ByteReader& reader) {
  CompactDecoder decoder(reader);
  return ReadPageHeader(decoder);
}

}  // namespace trajbench::argoverse2
