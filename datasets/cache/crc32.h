// CRC-32 (zlib's polynomial 0xEDB88320, as in gzip and PNG) of a byte string: the checksum of
// every checked block of the cache format.
#ifndef TRAJBENCH_DATASETS_CACHE_CRC32_H_
#define TRAJBENCH_DATASETS_CACHE_CRC32_H_

#include <cstdint>
#include <string_view>

namespace trajbench::cache {

uint32_t Crc32(std::string_view bytes);

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_CRC32_H_
