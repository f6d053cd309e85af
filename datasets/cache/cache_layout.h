// The byte layout of a scene cache file (little endian), shared by SceneCacheWriter and
// SceneCacheReader:
//
//   leading block   magic "TBSCACHE", u32 format_version, u32 header_size,
//                   EncodeCacheHeader bytes (header_size), u32 CRC-32 of those bytes
//   scene records   EncodeScene bytes, back to back (see scene_record.h)
//   index           varint num_scenes; varint number of drop reasons, each a varint-length
//                   string and a zigzag varint count; then per scene a varint-length id and
//                   varints offset, input_size, truth_size
//   footer          u64 index_offset, u64 index_size, u32 CRC-32 of the index, "TBCX"
#ifndef TRAJBENCH_DATASETS_CACHE_CACHE_LAYOUT_H_
#define TRAJBENCH_DATASETS_CACHE_CACHE_LAYOUT_H_

#include <cstddef>
#include <string_view>

namespace trajbench::cache {

inline constexpr std::string_view kCacheMagic = "TBSCACHE";
inline constexpr std::string_view kFooterMagic = "TBCX";
inline constexpr size_t kLeadingFixedSize = 16;  // magic, version, header size
inline constexpr size_t kFooterSize = 24;
inline constexpr size_t kMaxHeaderBytes = size_t{1} << 20;

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_CACHE_LAYOUT_H_
