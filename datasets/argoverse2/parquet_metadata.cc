#include "datasets/argoverse2/parquet_metadata.h"

#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/thrift_compact.h"
#include "datasets/argoverse2/thrift_fields.h"
#include "datasets/argoverse2/thrift_struct.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::Status StructFieldError(const std::string& context, uint64_t offset,
                              const std::string& what) {
  return absl::DataLossError(absl::StrCat(context, ": offset ", offset, ": ", what));
}

absl::StatusOr<PhysicalType> ToPhysicalType(int32_t value, uint64_t offset,
                                            const std::string& context) {
  if (value < 0 || value > static_cast<int32_t>(PhysicalType::kFixedLenByteArray)) {
    return StructFieldError(context, offset, absl::StrCat("unknown physical type ", value));
  }
  return static_cast<PhysicalType>(value);
}

absl::StatusOr<Repetition> ToRepetition(int32_t value, uint64_t offset,
                                        const std::string& context) {
  if (value < 0 || value > static_cast<int32_t>(Repetition::kRepeated)) {
    return StructFieldError(context, offset, absl::StrCat("unknown repetition type ", value));
  }
  return static_cast<Repetition>(value);
}

absl::StatusOr<LogicalType> ReadIntType(CompactDecoder& decoder, LogicalType logical) {
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(logical.integer_bit_width,
                                       ReadI8Field(decoder, field, "IntType.bitWidth"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(logical.integer_is_signed,
                                       ReadBoolField(decoder, field, "IntType.isSigned"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b110, decoder.offset(), "IntType"));
  return logical;
}

// LogicalType is a union: exactly one member, each member a struct.
absl::StatusOr<LogicalType> ReadLogicalType(CompactDecoder& decoder) {
  std::optional<LogicalType> result;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        const uint64_t at = decoder.offset();
        TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kStruct, at, "LogicalType"));
        if (result.has_value()) {
          return StructFieldError("LogicalType", at, "union with more than one member");
        }
        LogicalType logical;
        logical.kind = static_cast<LogicalTypeKind>(field.id);
        if (logical.kind == LogicalTypeKind::kInteger) {
          TRAJBENCH_ASSIGN_OR_RETURN(result, ReadIntType(decoder, logical));
          return absl::OkStatus();
        }
        result = logical;
        return decoder.Skip(CompactType::kStruct);
      }));
  if (!result.has_value()) {
    return StructFieldError("LogicalType", decoder.offset(), "union without a member");
  }
  return *result;
}

absl::StatusOr<SchemaElement> ReadSchemaElement(CompactDecoder& decoder) {
  SchemaElement element;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        const uint64_t at = decoder.offset();
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw,
                                       ReadI32Field(decoder, field, "SchemaElement.type"));
            TRAJBENCH_ASSIGN_OR_RETURN(element.type, ToPhysicalType(raw, at, "SchemaElement.type"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(element.type_length,
                                       ReadI32Field(decoder, field, "SchemaElement.type_length"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                const int32_t raw, ReadI32Field(decoder, field, "SchemaElement.repetition_type"));
            TRAJBENCH_ASSIGN_OR_RETURN(element.repetition_type,
                                       ToRepetition(raw, at, "SchemaElement.repetition_type"));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_ASSIGN_OR_RETURN(element.name,
                                       ReadStringField(decoder, field, "SchemaElement.name"));
            return absl::OkStatus();
          }
          case 5: {
            TRAJBENCH_ASSIGN_OR_RETURN(element.num_children,
                                       ReadI32Field(decoder, field, "SchemaElement.num_children"));
            return absl::OkStatus();
          }
          case 6: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                const int32_t raw, ReadI32Field(decoder, field, "SchemaElement.converted_type"));
            element.converted_type = static_cast<ConvertedType>(raw);
            return absl::OkStatus();
          }
          case 10: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kStruct, at, "SchemaElement.logicalType"));
            absl::StatusOr<LogicalType> logical = ReadLogicalType(decoder);
            if (!logical.ok()) return WithContext(logical.status(), "SchemaElement.logicalType");
            element.logical_type = *logical;
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckRequiredFields(seen, FieldBit(4), decoder.offset(), "SchemaElement"));
  return element;
}

absl::StatusOr<ColumnMetaData> ReadColumnMetaData(CompactDecoder& decoder) {
  ColumnMetaData meta;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        const uint64_t at = decoder.offset();
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw,
                                       ReadI32Field(decoder, field, "ColumnMetaData.type"));
            TRAJBENCH_ASSIGN_OR_RETURN(meta.type, ToPhysicalType(raw, at, "ColumnMetaData.type"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, at, "ColumnMetaData.encodings"));
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.encodings, ReadThriftList<Encoding>(
                                    decoder, CompactType::kI32, "ColumnMetaData.encodings",
                                    [](CompactDecoder& d) -> absl::StatusOr<Encoding> {
                                      TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw, d.ReadI32());
                                      return static_cast<Encoding>(raw);
                                    }));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, at, "ColumnMetaData.path_in_schema"));
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.path_in_schema,
                ReadThriftList<std::string>(decoder, CompactType::kBinary,
                                            "ColumnMetaData.path_in_schema",
                                            [](CompactDecoder& d) { return d.ReadString(); }));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_ASSIGN_OR_RETURN(const int32_t raw,
                                       ReadI32Field(decoder, field, "ColumnMetaData.codec"));
            meta.codec = static_cast<CompressionCodec>(raw);
            return absl::OkStatus();
          }
          case 5: {
            TRAJBENCH_ASSIGN_OR_RETURN(meta.num_values,
                                       ReadI64Field(decoder, field, "ColumnMetaData.num_values"));
            return absl::OkStatus();
          }
          case 6: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.total_uncompressed_size,
                ReadI64Field(decoder, field, "ColumnMetaData.total_uncompressed_size"));
            return absl::OkStatus();
          }
          case 7: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.total_compressed_size,
                ReadI64Field(decoder, field, "ColumnMetaData.total_compressed_size"));
            return absl::OkStatus();
          }
          case 9: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.data_page_offset,
                ReadI64Field(decoder, field, "ColumnMetaData.data_page_offset"));
            return absl::OkStatus();
          }
          case 11: {
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.dictionary_page_offset,
                ReadI64Field(decoder, field, "ColumnMetaData.dictionary_page_offset"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  constexpr uint64_t kRequired = 0b1011111110;  // fields 1-7 and 9
  TRAJBENCH_RETURN_IF_ERROR(
      CheckRequiredFields(seen, kRequired, decoder.offset(), "ColumnMetaData"));
  return meta;
}

absl::StatusOr<ColumnChunk> ReadColumnChunk(CompactDecoder& decoder) {
  ColumnChunk chunk;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(chunk.file_path,
                                       ReadStringField(decoder, field, "ColumnChunk.file_path"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(chunk.file_offset,
                                       ReadI64Field(decoder, field, "ColumnChunk.file_offset"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_RETURN_IF_ERROR(CheckFieldType(field, CompactType::kStruct, decoder.offset(),
                                                     "ColumnChunk.meta_data"));
            absl::StatusOr<ColumnMetaData> meta = ReadColumnMetaData(decoder);
            if (!meta.ok()) return WithContext(meta.status(), "ColumnChunk.meta_data");
            chunk.meta_data = *std::move(meta);
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckRequiredFields(seen, FieldBit(2), decoder.offset(), "ColumnChunk"));
  return chunk;
}

absl::StatusOr<RowGroup> ReadRowGroup(CompactDecoder& decoder) {
  RowGroup group;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, decoder.offset(), "RowGroup.columns"));
            TRAJBENCH_ASSIGN_OR_RETURN(
                group.columns, ReadThriftList<ColumnChunk>(decoder, CompactType::kStruct,
                                                           "RowGroup.columns", ReadColumnChunk));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(group.total_byte_size,
                                       ReadI64Field(decoder, field, "RowGroup.total_byte_size"));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(group.num_rows,
                                       ReadI64Field(decoder, field, "RowGroup.num_rows"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b1110, decoder.offset(), "RowGroup"));
  return group;
}

absl::StatusOr<KeyValue> ReadKeyValue(CompactDecoder& decoder) {
  KeyValue entry;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(entry.key, ReadStringField(decoder, field, "KeyValue.key"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_ASSIGN_OR_RETURN(entry.value,
                                       ReadStringField(decoder, field, "KeyValue.value"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, FieldBit(1), decoder.offset(), "KeyValue"));
  return entry;
}

absl::StatusOr<FileMetaData> ReadFileMetaData(CompactDecoder& decoder) {
  FileMetaData meta;
  uint64_t seen = 0;
  TRAJBENCH_RETURN_IF_ERROR(
      ReadThriftStruct(decoder, [&](const FieldHeader& field) -> absl::Status {
        seen |= FieldBit(field.id);
        const uint64_t at = decoder.offset();
        switch (field.id) {
          case 1: {
            TRAJBENCH_ASSIGN_OR_RETURN(meta.version,
                                       ReadI32Field(decoder, field, "FileMetaData.version"));
            return absl::OkStatus();
          }
          case 2: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, at, "FileMetaData.schema"));
            TRAJBENCH_ASSIGN_OR_RETURN(meta.schema, ReadThriftList<SchemaElement>(
                                                        decoder, CompactType::kStruct,
                                                        "FileMetaData.schema", ReadSchemaElement));
            return absl::OkStatus();
          }
          case 3: {
            TRAJBENCH_ASSIGN_OR_RETURN(meta.num_rows,
                                       ReadI64Field(decoder, field, "FileMetaData.num_rows"));
            return absl::OkStatus();
          }
          case 4: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, at, "FileMetaData.row_groups"));
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.row_groups, ReadThriftList<RowGroup>(decoder, CompactType::kStruct,
                                                          "FileMetaData.row_groups", ReadRowGroup));
            return absl::OkStatus();
          }
          case 5: {
            TRAJBENCH_RETURN_IF_ERROR(
                CheckFieldType(field, CompactType::kList, at, "FileMetaData.key_value_metadata"));
            TRAJBENCH_ASSIGN_OR_RETURN(
                meta.key_value_metadata,
                ReadThriftList<KeyValue>(decoder, CompactType::kStruct,
                                         "FileMetaData.key_value_metadata", ReadKeyValue));
            return absl::OkStatus();
          }
          case 6: {
            TRAJBENCH_ASSIGN_OR_RETURN(meta.created_by,
                                       ReadStringField(decoder, field, "FileMetaData.created_by"));
            return absl::OkStatus();
          }
          default:
            return decoder.Skip(field.type);
        }
      }));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequiredFields(seen, 0b11110, decoder.offset(), "FileMetaData"));
  return meta;
}

}  // namespace

absl::StatusOr<FileMetaData> ParseFileMetaData(std::span<const uint8_t> bytes,
                                               uint64_t base_offset) {
  ByteReader reader(bytes, base_offset);
  CompactDecoder decoder(reader);
  absl::StatusOr<FileMetaData> meta = ReadFileMetaData(decoder);
  if (!meta.ok()) return WithContext(meta.status(), "FileMetaData");
  return meta;
}

}  // namespace trajbench::argoverse2
