// One scene as a self-checking record: the serialisation the cache stores and that can be used on
// its own (e.g. to ship a scene between processes of the scorer).
//
// Layout (little endian):
//   u32 input_size, u32 truth_size, u32 input_crc, u32 truth_crc,
//   input part (input_size bytes), truth part (truth_size bytes).
// Each part is one zstd frame (with its content size) of EncodeSceneInput / EncodeSceneTruth,
// and each CRC is zlib's CRC-32 of the compressed part. The input part can be decoded without
// reading the truth part.
//
// EncodeScene expects a scene that passes scene::ValidateScene and CheckEncodable (scene_codec.h);
// SceneCacheWriter checks both.
// Decoding fails with absl::DataLossError naming `where` and what is wrong: a short prefix, sizes
// that do not match the bytes, a CRC mismatch, a bad zstd frame, a frame over kMaxPartBytes, a
// malformed payload, or a decoded scene that fails scene::ValidateScene.
#ifndef TRAJBENCH_DATASETS_CACHE_SCENE_RECORD_H_
#define TRAJBENCH_DATASETS_CACHE_SCENE_RECORD_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"

namespace trajbench::cache {

inline constexpr size_t kRecordPrefixSize = 16;
inline constexpr size_t kMaxPartBytes = size_t{64} << 20;  // decompressed size of one part

struct RecordPrefix {
  uint32_t input_size = 0;
  uint32_t truth_size = 0;
  uint32_t input_crc = 0;
  uint32_t truth_crc = 0;
};

std::string EncodeScene(const scene::Scene& scene);

// `bytes` is exactly one record.
absl::StatusOr<scene::Scene> DecodeScene(std::string_view bytes, const std::string& where);

// `bytes` holds at least the first kRecordPrefixSize bytes of a record.
absl::StatusOr<RecordPrefix> ParseRecordPrefix(std::string_view bytes, const std::string& where);

// `bytes` is the prefix and the input part of a record (the truth part may follow or be absent).
absl::StatusOr<scene::SceneInput> DecodeSceneInputOfRecord(std::string_view bytes,
                                                           const std::string& where);

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_SCENE_RECORD_H_
