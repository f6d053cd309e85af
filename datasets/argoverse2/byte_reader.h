// A bounds-checked forward cursor over an immutable byte span.
//
// Every read either succeeds and advances the cursor or fails with an absl::Status that names the
// absolute offset (base_offset + position) at which it failed, leaving the cursor unchanged. No
// read ever touches a byte outside the span. Multi-byte fixed-width integers are little-endian;
// ULEB128 varints are limited to 10 bytes and rejected when their value does not fit in 64 bits.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_BYTE_READER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_BYTE_READER_H_

#include <cstddef>
#include <cstdint>
#include <span>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace trajbench::argoverse2 {

// Maps an unsigned zigzag encoding back to the signed value (0 -> 0, 1 -> -1, 2 -> 1, ...).
int64_t ZigZagDecode(uint64_t encoded);

class ByteReader {
 public:
  // `base_offset` is the offset of data[0] within the enclosing file; it only affects messages.
  explicit ByteReader(std::span<const uint8_t> data, uint64_t base_offset = 0);

  size_t position() const { return position_; }
  size_t remaining() const { return data_.size() - position_; }
  uint64_t offset() const { return base_offset_ + position_; }

  absl::StatusOr<uint8_t> ReadByte();
  absl::StatusOr<uint64_t> ReadUleb128();
  // A ULEB128 varint holding a zigzag-encoded signed integer.
  absl::StatusOr<int64_t> ReadZigZag();
  absl::StatusOr<uint32_t> ReadFixed32();
  absl::StatusOr<uint64_t> ReadFixed64();
  absl::StatusOr<double> ReadDouble();
  // The next `count` bytes as a view into the underlying span.
  absl::StatusOr<std::span<const uint8_t>> ReadBytes(size_t count);
  absl::Status Skip(size_t count);

 private:
  absl::Status Truncated(size_t wanted) const;

  std::span<const uint8_t> data_;
  uint64_t base_offset_;
  size_t position_ = 0;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_BYTE_READER_H_
