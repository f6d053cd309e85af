// The byte layout of one TFRecord record, shared by the reader and the writer:
//
//   offset 0            uint64 little-endian  length N of the data
//   offset 8            uint32 little-endian  MaskTfRecordCrc(Crc32c(the 8 length bytes))
//   offset 12           N bytes               data
//   offset 12 + N       uint32 little-endian  MaskTfRecordCrc(Crc32c(data))
//
// A record therefore occupies N + 16 bytes; a file is records back to back with nothing between.
#ifndef TRAJBENCH_DATASETS_WAYMO_TFRECORD_FORMAT_H_
#define TRAJBENCH_DATASETS_WAYMO_TFRECORD_FORMAT_H_

#include <cstdint>

namespace trajbench::waymo {

inline constexpr uint64_t kTfRecordLengthBytes = 8;
inline constexpr uint64_t kTfRecordCrcBytes = 4;
inline constexpr uint64_t kTfRecordHeaderBytes = kTfRecordLengthBytes + kTfRecordCrcBytes;
inline constexpr uint64_t kTfRecordOverheadBytes = kTfRecordHeaderBytes + kTfRecordCrcBytes;

// Little-endian load / store of `Bytes` bytes (Bytes <= 8) at p.
template <int Bytes>
uint64_t LoadLittleEndian(const unsigned char* p) {
  uint64_t value = 0;
  for (int i = Bytes - 1; i >= 0; --i) value = (value << 8) | p[i];
  return value;
}

template <int Bytes>
void StoreLittleEndian(uint64_t value, unsigned char* p) {
  for (int i = 0; i < Bytes; ++i) {
    p[i] = static_cast<unsigned char>(value & 0xFFu);
    value >>= 8;
  }
}

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_TFRECORD_FORMAT_H_
