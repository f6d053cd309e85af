// CRC-32C (Castagnoli; reflected polynomial 0x82F63B78, initial value and final XOR 0xFFFFFFFF)
// and the masking that TFRecord applies to every stored CRC.
//
// Crc32c(data) is the standard CRC-32C of the bytes, e.g. Crc32c("123456789") == 0xE3069283.
// MaskTfRecordCrc(crc) == ((crc >> 15) | (crc << 17)) + 0xa282ead8 (mod 2^32): TFRecord stores
// masked CRCs so that a CRC computed over data that itself contains CRCs stays well distributed.
// Both functions are pure and thread-safe.
#ifndef TRAJBENCH_DATASETS_WAYMO_CRC32C_H_
#define TRAJBENCH_DATASETS_WAYMO_CRC32C_H_

#include <cstdint>
#include <string_view>

namespace trajbench::waymo {

// The CRC-32C of `data` (any length, including empty: Crc32c("") == 0).
uint32_t Crc32c(std::string_view data);

// The TFRecord mask of a CRC-32C value.
uint32_t MaskTfRecordCrc(uint32_t crc);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_CRC32C_H_
