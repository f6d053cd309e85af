#include "datasets/cache/scene_record.h"

#include <zstd.h>

#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/cache/crc32.h"
#include "datasets/cache/scene_codec.h"
#include "datasets/cache/wire.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::cache {
namespace {

constexpr int kZstdLevel = 6;

std::string Compress(const std::string& raw) {
  std::string out(ZSTD_compressBound(raw.size()), '\0');
  const size_t size = ZSTD_compress(out.data(), out.size(), raw.data(), raw.size(), kZstdLevel);
  // ZSTD_compress into a buffer of ZSTD_compressBound bytes cannot fail.
  out.resize(ZSTD_isError(size) ? 0 : size);
  return out;
}

absl::StatusOr<std::string> Decompress(std::string_view frame, const std::string& where) {
  const unsigned long long size = ZSTD_getFrameContentSize(frame.data(), frame.size());
  if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN) {
    return absl::DataLossError(absl::StrCat(where, ": not a zstd frame with a content size"));
  }
  if (size > kMaxPartBytes) {
    return absl::DataLossError(
        absl::StrCat(where, ": decompressed size ", size, " exceeds the limit ", kMaxPartBytes));
  }
  std::string raw(static_cast<size_t>(size), '\0');
  const size_t produced = ZSTD_decompress(raw.data(), raw.size(), frame.data(), frame.size());
  if (ZSTD_isError(produced)) {
    return absl::DataLossError(absl::StrCat(where, ": zstd: ", ZSTD_getErrorName(produced)));
  }
  if (produced != raw.size()) {
    return absl::DataLossError(absl::StrCat(where, ": zstd produced ", produced,
                                            " bytes, the frame announced ", raw.size()));
  }
  return raw;
}

// The checked, decompressed bytes of one part.
absl::StatusOr<std::string> OpenPart(std::string_view part, uint32_t crc,
                                     const std::string& where) {
  const uint32_t actual = Crc32(part);
  if (actual != crc) {
    return absl::DataLossError(
        absl::StrCat(where, ": checksum mismatch (stored ", crc, ", computed ", actual, ")"));
  }
  return Decompress(part, where);
}

absl::Status NotValid(const absl::Status& status, const std::string& where) {
  return absl::DataLossError(
      absl::StrCat(where, ": decoded scene is not valid: ", std::string(status.message())));
}

}  // namespace

std::string EncodeScene(const scene::Scene& scene) {
  const std::string input = Compress(EncodeSceneInput(scene.input));
  const std::string truth = Compress(EncodeSceneTruth(scene.truth));
  std::string record;
  record.reserve(kRecordPrefixSize + input.size() + truth.size());
  WireWriter out(&record);
  out.PutFixed32(static_cast<uint32_t>(input.size()));
  out.PutFixed32(static_cast<uint32_t>(truth.size()));
  out.PutFixed32(Crc32(input));
  out.PutFixed32(Crc32(truth));
  out.PutBytes(input);
  out.PutBytes(truth);
  return record;
}

absl::StatusOr<RecordPrefix> ParseRecordPrefix(std::string_view bytes, const std::string& where) {
  WireReader in(bytes, absl::StrCat(where, " record prefix"));
  RecordPrefix prefix;
  TRAJBENCH_ASSIGN_OR_RETURN(prefix.input_size, in.ReadFixed32("input size"));
  TRAJBENCH_ASSIGN_OR_RETURN(prefix.truth_size, in.ReadFixed32("truth size"));
  TRAJBENCH_ASSIGN_OR_RETURN(prefix.input_crc, in.ReadFixed32("input crc"));
  TRAJBENCH_ASSIGN_OR_RETURN(prefix.truth_crc, in.ReadFixed32("truth crc"));
  return prefix;
}

absl::StatusOr<scene::SceneInput> DecodeSceneInputOfRecord(std::string_view bytes,
                                                           const std::string& where) {
  TRAJBENCH_ASSIGN_OR_RETURN(const RecordPrefix prefix, ParseRecordPrefix(bytes, where));
  if (bytes.size() - kRecordPrefixSize < prefix.input_size) {
    return absl::DataLossError(absl::StrCat(where, ": input part of ", prefix.input_size,
                                            " bytes, only ", bytes.size() - kRecordPrefixSize,
                                            " bytes follow the prefix"));
  }
  const std::string part_where = absl::StrCat(where, " input");
  TRAJBENCH_ASSIGN_OR_RETURN(
      const std::string raw,
      OpenPart(bytes.substr(kRecordPrefixSize, prefix.input_size), prefix.input_crc, part_where));
  TRAJBENCH_ASSIGN_OR_RETURN(scene::SceneInput input, DecodeSceneInput(raw, part_where));
  if (absl::Status status = scene::ValidateSceneInput(input); !status.ok()) {
    return NotValid(status, where);
  }
  return input;
}

absl::StatusOr<scene::Scene> DecodeScene(std::string_view bytes, const std::string& where) {
  TRAJBENCH_ASSIGN_OR_RETURN(const RecordPrefix prefix, ParseRecordPrefix(bytes, where));
  const uint64_t expected = uint64_t{kRecordPrefixSize} + prefix.input_size + prefix.truth_size;
  if (bytes.size() != expected) {
    return absl::DataLossError(absl::StrCat(where, ": record of ", bytes.size(),
                                            " bytes, its prefix announces ", expected));
  }
  scene::Scene scene;
  TRAJBENCH_ASSIGN_OR_RETURN(scene.input, DecodeSceneInputOfRecord(bytes, where));
  const std::string part_where = absl::StrCat(where, " truth");
  TRAJBENCH_ASSIGN_OR_RETURN(
      const std::string raw,
      OpenPart(bytes.substr(kRecordPrefixSize + prefix.input_size), prefix.truth_crc, part_where));
  TRAJBENCH_ASSIGN_OR_RETURN(scene.truth, DecodeSceneTruth(raw, part_where));
  if (absl::Status status = scene::ValidateScene(scene); !status.ok()) {
    return NotValid(status, where);
  }
  return scene;
}

}  // namespace trajbench::cache
