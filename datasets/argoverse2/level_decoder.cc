#include "datasets/argoverse2/level_decoder.h"

#include <algorithm>
#include <bit>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/byte_reader.h"
#include "datasets/argoverse2/rle_hybrid.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::Status DecodeHybrid(std::span<const uint8_t> data, uint64_t base_offset, int max_level,
                          std::span<uint32_t> out) {
  if (max_level < 0 || max_level > 255) {
    return absl::InvalidArgumentError(absl::StrCat("maximum level ", max_level));
  }
  const int bit_width = std::bit_width(static_cast<unsigned>(max_level));
  RleHybridDecoder decoder(data, bit_width, base_offset);
  TRAJBENCH_RETURN_IF_ERROR(decoder.Decode(out));
  const auto above = std::find_if(out.begin(), out.end(), [max_level](uint32_t level) {
    return level > static_cast<uint32_t>(max_level);
  });
  if (above != out.end()) {
    return absl::DataLossError(absl::StrCat("offset ", base_offset, ": level ", *above,
                                            " at index ", above - out.begin(),
                                            " exceeds the maximum ", max_level));
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<size_t> DecodeLevelsV1(std::span<const uint8_t> data, uint64_t base_offset,
                                      Encoding encoding, int max_level, std::span<uint32_t> out) {
  if (max_level == 0) {
    std::fill(out.begin(), out.end(), 0u);
    return 0;
  }
  if (encoding != Encoding::kRle) {
    return absl::UnimplementedError(absl::StrCat(
        "offset ", base_offset, ": unsupported level encoding ", EncodingName(encoding)));
  }
  ByteReader reader(data, base_offset);
  TRAJBENCH_ASSIGN_OR_RETURN(const uint32_t length, reader.ReadFixed32());
  if (length > reader.remaining()) {
    return absl::DataLossError(absl::StrCat("offset ", base_offset, ": levels of ", length,
                                            " bytes, only ", reader.remaining(), " remain"));
  }
  TRAJBENCH_RETURN_IF_ERROR(DecodeHybrid(data.subspan(4, length), base_offset + 4, max_level, out));
  return size_t{4} + length;
}

absl::Status DecodeLevelsV2(std::span<const uint8_t> data, uint64_t base_offset, int max_level,
                            std::span<uint32_t> out) {
  if (max_level == 0) {
    if (!data.empty()) {
      return absl::DataLossError(absl::StrCat("offset ", base_offset, ": ", data.size(),
                                              " level bytes for a column without levels"));
    }
    std::fill(out.begin(), out.end(), 0u);
    return absl::OkStatus();
  }
  return DecodeHybrid(data, base_offset, max_level, out);
}

}  // namespace trajbench::argoverse2
