#include "datasets/argoverse2/dictionary_indices.h"

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/rle_hybrid.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {

absl::Status DecodeDictionaryIndices(std::span<const uint8_t> data, uint64_t base_offset,
                                     size_t dictionary_size, std::span<uint32_t> out) {
  if (out.empty()) return absl::OkStatus();
  if (data.empty()) {
    return absl::OutOfRangeError(
        absl::StrCat("offset ", base_offset, ": dictionary indices without a bit-width byte"));
  }
  const int bit_width = data[0];
  if (bit_width > kMaxRleBitWidth) {
    return absl::DataLossError(
        absl::StrCat("offset ", base_offset, ": dictionary index bit width ", bit_width));
  }
  RleHybridDecoder decoder(data.subspan(1), bit_width, base_offset + 1);
  TRAJBENCH_RETURN_IF_ERROR(decoder.Decode(out));
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i] >= dictionary_size) {
      return absl::DataLossError(absl::StrCat("offset ", base_offset, ": dictionary index ", i,
                                              " is ", out[i], ", the dictionary has ",
                                              dictionary_size, " entries"));
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::argoverse2
