// Little-endian primitives of the cache format: fixed-width integers, LEB128 varints, zigzag
// signed varints and length-prefixed strings.
//
// WireWriter appends to a std::string. WireReader is a bounded cursor over bytes it does not own:
// every read checks the remaining length first and fails with absl::DataLossError naming
// `where`, the offset and the field, so that a truncated or corrupted input never reads out of
// bounds. A varint longer than 10 bytes or overflowing 64 bits is an error.
#ifndef TRAJBENCH_DATASETS_CACHE_WIRE_H_
#define TRAJBENCH_DATASETS_CACHE_WIRE_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::cache {

class WireWriter {
 public:
  explicit WireWriter(std::string* out) : out_(out) {}

  void PutU8(uint8_t value);
  void PutFixed32(uint32_t value);
  void PutFixed64(uint64_t value);
  void PutDouble(double value);  // the IEEE-754 bits as PutFixed64
  void PutVarint(uint64_t value);
  void PutSignedVarint(int64_t value);     // zigzag
  void PutString(std::string_view value);  // varint length, then the bytes
  void PutBytes(std::string_view value);   // the bytes only

 private:
  std::string* out_;
};

class WireReader {
 public:
  // `where` names the input in error messages (e.g. "cache 'a.tbc' scene 3 input").
  WireReader(std::string_view data, std::string where) : data_(data), where_(std::move(where)) {}
  // The reader would outlive a temporary string.
  WireReader(std::string&& data, std::string where) = delete;

  size_t offset() const { return offset_; }
  size_t remaining() const { return data_.size() - offset_; }
  const std::string& where() const { return where_; }

  absl::StatusOr<uint8_t> ReadU8(const char* field);
  absl::StatusOr<uint32_t> ReadFixed32(const char* field);
  absl::StatusOr<uint64_t> ReadFixed64(const char* field);
  absl::StatusOr<double> ReadDouble(const char* field);
  absl::StatusOr<uint64_t> ReadVarint(const char* field);
  absl::StatusOr<int64_t> ReadSignedVarint(const char* field);
  // out.size() consecutive varints, as ReadVarint each (the same errors), in one tight loop.
  absl::Status ReadVarints(std::span<uint64_t> out, const char* field);
  absl::StatusOr<std::string_view> ReadBytes(size_t size, const char* field);
  // A string of at most max_size bytes.
  absl::StatusOr<std::string> ReadString(size_t max_size, const char* field);
  // A varint count that must be <= max_count; used before every allocation.
  absl::StatusOr<size_t> ReadCount(size_t max_count, const char* field);
  // A signed varint that must lie in [min, max].
  absl::StatusOr<int64_t> ReadSignedInRange(int64_t min, int64_t max, const char* field);

  // DataLossError "<where> offset <offset>: <field>: <what>".
  absl::Status Error(const char* field, const std::string& what) const;
  // OK when every byte was consumed, else an error naming the trailing bytes.
  absl::Status ExpectEnd() const;

 private:
  std::string_view data_;
  std::string where_;
  size_t offset_ = 0;
};

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_WIRE_H_
