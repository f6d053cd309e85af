// Decoder for Parquet's RLE / bit-packed hybrid encoding (definition / repetition levels,
// dictionary indices, RLE booleans), without the optional 4-byte length prefix.
//
// The data is a sequence of runs, each introduced by a ULEB128 header h: h & 1 == 0 is an RLE run
// of h >> 1 copies of one value stored in ceil(bit_width / 8) little-endian bytes; h & 1 == 1 is a
// bit-packed run of (h >> 1) groups of 8 values, bit_width bits each, packed least significant bit
// first. A bit-packed run cut short by the end of the data yields the values whose bits are all
// present. Decode fills the whole output span or fails (truncated data, an RLE value wider than the
// bit width, a bit width outside 0..32); successive calls continue where the last one stopped, so
// the output size is the caller's bound. Errors name the file offset.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_RLE_HYBRID_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_RLE_HYBRID_H_

#include <cstddef>
#include <cstdint>
#include <span>

#include "absl/status/status.h"
#include "datasets/argoverse2/byte_reader.h"

namespace trajbench::argoverse2 {

inline constexpr int kMaxRleBitWidth = 32;

class RleHybridDecoder {
 public:
  // `base_offset` is the file offset of data[0], for messages.
  RleHybridDecoder(std::span<const uint8_t> data, int bit_width, uint64_t base_offset = 0);

  absl::Status Decode(std::span<uint32_t> out);

  // Bytes of the data taken by the runs started so far.
  size_t bytes_consumed() const { return reader_.position(); }

 private:
  absl::Status StartRun();
  uint32_t UnpackNext();

  ByteReader reader_;
  int bit_width_;
  uint64_t run_remaining_ = 0;
  bool bit_packed_ = false;
  uint32_t repeated_value_ = 0;
  std::span<const uint8_t> packed_;
  uint64_t packed_index_ = 0;
};

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_RLE_HYBRID_H_
