// An encoder for the Thrift compact protocol, the counterpart of CompactDecoder, as far as Parquet
// metadata needs it.
//
// The caller drives the encoding: BeginStruct, then for each field a field header (or a whole
// field through a Write*Field helper) followed by its value, then EndStruct, which writes the stop
// byte. A field header uses the short form (delta << 4 | type) when the id is 1..15 above the
// previous field id of the same struct, else the long form (type byte, zigzag i16 id). Boolean
// struct fields carry their value in the header (WriteBoolField); booleans inside lists are
// written with WriteBoolElement (1 = true, 0 = false, as the specification says; the decoder also
// takes 2 for false). i16 / i32 / i64 are zigzag ULEB128 varints, doubles 8 little-endian bytes,
// binaries a ULEB128 length and the bytes. Misuse (a field header outside a struct, a kStop or
// boolean type in WriteFieldHeader, EndStruct without an open struct, Finish with a struct still
// open) is recorded, and Finish then fails with a message naming the byte offset of the first
// misuse.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_WRITER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_WRITER_H_

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/thrift_compact.h"

namespace trajbench::argoverse2 {

// The zigzag mapping of a signed integer (0 -> 0, -1 -> 1, 1 -> 2, ...).
uint64_t ZigZagEncode(int64_t value);

// Appends `value` as a ULEB128 varint.
void AppendUleb128(uint64_t value, std::vector<uint8_t>& out);

class CompactEncoder {
 public:
  void BeginStruct();
  // Writes the stop byte of the innermost open struct.
  void EndStruct();
  // For every type but kStop and the boolean types (use WriteBoolField for those).
  void WriteFieldHeader(CompactType type, int16_t id);
  void WriteBoolField(int16_t id, bool value);

  void WriteBoolElement(bool value);
  void WriteI8(int8_t value);
  void WriteI16(int16_t value);
  void WriteI32(int32_t value);
  void WriteI64(int64_t value);
  void WriteDouble(double value);
  void WriteBinary(std::span<const uint8_t> value);
  void WriteString(const std::string& value);
  // `size` elements of `element_type` follow, each written with the plain Write* call.
  void WriteListHeader(CompactType element_type, uint32_t size);

  // A field header and its value.
  void WriteI8Field(int16_t id, int8_t value);
  void WriteI32Field(int16_t id, int32_t value);
  void WriteI64Field(int16_t id, int64_t value);
  void WriteStringField(int16_t id, const std::string& value);
  // A field header of type kStruct followed by BeginStruct.
  void BeginStructField(int16_t id);
  // A field header of type kList followed by the list header.
  void BeginListField(int16_t id, CompactType element_type, uint32_t size);

  // The bytes written, or the first misuse. The encoder must not be used afterwards.
  absl::StatusOr<std::vector<uint8_t>> Finish();

 private:
  // A field header of any type but kStop, without the type check of WriteFieldHeader.
  void WriteHeaderBytes(CompactType type, int16_t id);
  void Misuse(const std::string& what);

  std::vector<uint8_t> bytes_;
  // The last field id of each open struct, innermost last.
  std::vector<int16_t> last_field_ids_;
  absl::Status status_;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_WRITER_H_
