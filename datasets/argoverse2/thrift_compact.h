// A decoder for the Thrift compact protocol, as far as Parquet metadata needs it.
//
// The caller drives the decoding: BeginStruct, then ReadFieldHeader until it returns a kStop
// header, reading or Skip()-ing each field's value, then EndStruct. Boolean struct fields carry
// their value in the field header; booleans inside lists, sets and maps are read with
// ReadBoolElement. Nested structs and containers count towards a nesting-depth limit, so hostile
// input cannot make the decoder recurse without bound, and every declared size is checked against
// the bytes that remain before anything is allocated. Errors name the absolute byte offset; after
// an error the decoder's state is unspecified and it must not be used further.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_H_

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/byte_reader.h"

namespace trajbench::argoverse2 {

// The compact protocol's type ids (the low nibble of a field header).
enum class CompactType : uint8_t {
  kStop = 0,
  kBoolTrue = 1,
  kBoolFalse = 2,
  kI8 = 3,
  kI16 = 4,
  kI32 = 5,
  kI64 = 6,
  kDouble = 7,
  kBinary = 8,
  kList = 9,
  kSet = 10,
  kMap = 11,
  kStruct = 12,
};

struct FieldHeader {
  CompactType type = CompactType::kStop;
  int16_t id = 0;
  // Only meaningful for boolean fields (type kBoolTrue or kBoolFalse).
  bool bool_value = false;
};

// Header of a list or set: `size` elements of `element_type` follow.
struct ListHeader {
  CompactType element_type = CompactType::kStop;
  uint32_t size = 0;
};

struct MapHeader {
  CompactType key_type = CompactType::kStop;
  CompactType value_type = CompactType::kStop;
  uint32_t size = 0;
};

inline constexpr int kDefaultThriftMaxDepth = 64;

class CompactDecoder {
 public:
  // `bytes` must outlive the decoder; the decoder advances it.
  explicit CompactDecoder(ByteReader& bytes, int max_depth = kDefaultThriftMaxDepth);

  uint64_t offset() const { return bytes_.offset(); }

  absl::Status BeginStruct();
  // Must follow the kStop header of the innermost open struct.
  absl::Status EndStruct();
  absl::StatusOr<FieldHeader> ReadFieldHeader();

  absl::StatusOr<bool> ReadBoolElement();
  absl::StatusOr<int8_t> ReadI8();
  absl::StatusOr<int16_t> ReadI16();
  absl::StatusOr<int32_t> ReadI32();
  absl::StatusOr<int64_t> ReadI64();
  absl::StatusOr<double> ReadDouble();
  // A view into the underlying bytes, valid as long as they are.
  absl::StatusOr<std::span<const uint8_t>> ReadBinary();
  absl::StatusOr<std::string> ReadString();
  absl::StatusOr<ListHeader> ReadListHeader();
  absl::StatusOr<MapHeader> ReadMapHeader();

  // Skips one value of `type` (a whole struct, list, set or map included). For boolean struct
  // fields there is nothing left to skip once the header is read.
  absl::Status Skip(CompactType type);

 private:
  // Skips one element of a list, set or map, where booleans occupy a byte.
  absl::Status SkipElement(CompactType type);
  absl::Status EnterNesting();
  absl::StatusOr<CompactType> ToType(uint8_t nibble, uint64_t at) const;
  absl::Status Error(uint64_t at, const std::string& what) const;

  ByteReader& bytes_;
  int max_depth_;
  int depth_ = 0;
  // The last field id of each open struct, innermost last.
  std::vector<int16_t> last_field_ids_;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_THRIFT_COMPACT_H_
