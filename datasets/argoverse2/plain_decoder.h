// Decoder for Parquet's PLAIN encoding of the physical types.
//
// BOOLEAN values are bit-packed, least significant bit first; INT32, INT64, FLOAT and DOUBLE are
// little-endian fixed width; BYTE_ARRAY values are a 4-byte little-endian length and the bytes;
// FIXED_LEN_BYTE_ARRAY values are type_length bytes each. Every Read* appends exactly `count`
// values to `out` or fails without appending (data too short, a length running past the data);
// consecutive reads continue where the last one ended. Sizes are checked against the remaining
// bytes before anything is allocated. INT96 is not supported. Errors name the file offset.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PLAIN_DECODER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PLAIN_DECODER_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "datasets/argoverse2/byte_reader.h"

namespace trajbench::argoverse2 {

class PlainDecoder {
 public:
  // `base_offset` is the file offset of data[0], for messages.
  explicit PlainDecoder(std::span<const uint8_t> data, uint64_t base_offset = 0);

  absl::Status ReadBooleans(size_t count, std::vector<bool>& out);
  absl::Status ReadInt32(size_t count, std::vector<int32_t>& out);
  absl::Status ReadInt64(size_t count, std::vector<int64_t>& out);
  absl::Status ReadFloat(size_t count, std::vector<float>& out);
  absl::Status ReadDouble(size_t count, std::vector<double>& out);
  absl::Status ReadByteArrays(size_t count, std::vector<std::string>& out);
  absl::Status ReadFixedLenByteArrays(size_t count, int32_t type_length,
                                      std::vector<std::string>& out);

  // Bytes used so far; a partly used boolean byte counts as used.
  size_t bytes_consumed() const;

 private:
  absl::Status CheckFixedWidth(size_t count, size_t width) const;

  ByteReader reader_;
  // Bits of the current boolean byte already used (0 = none, a fresh byte is read next).
  int bit_position_ = 0;
  uint8_t bool_byte_ = 0;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PLAIN_DECODER_H_
