#include "datasets/cache/crc32.h"

#include <zlib.h>

#include <algorithm>
#include <cstddef>
#include <limits>

namespace trajbench::cache {

uint32_t Crc32(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  // zlib takes uInt lengths: feed large inputs in chunks.
  constexpr size_t kChunk = std::numeric_limits<uInt>::max();
  for (size_t begin = 0; begin < bytes.size(); begin += kChunk) {
    const size_t size = std::min(kChunk, bytes.size() - begin);
    crc = crc32(crc, reinterpret_cast<const Bytef*>(bytes.data() + begin), static_cast<uInt>(size));
  }
  return static_cast<uint32_t>(crc);
}

}  // namespace trajbench::cache
