// Decoder for the value section of a dictionary-encoded data page (RLE_DICTIONARY, or the legacy
// PLAIN_DICTIONARY label, which is laid out the same way).
//
// The section is one byte holding the index bit width (0..32) followed by RLE / bit-packed hybrid
// data. DecodeDictionaryIndices fills `out` with exactly out.size() indices, or fails when the
// data is malformed or an index is not smaller than `dictionary_size` (the dictionary page's
// num_values). Errors name the file offset (`base_offset` is that of data[0]).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_DICTIONARY_INDICES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_DICTIONARY_INDICES_H_

#include <cstddef>
#include <cstdint>
#include <span>

#include "absl/status/status.h"

namespace trajbench::argoverse2 {

absl::Status DecodeDictionaryIndices(std::span<const uint8_t> data, uint64_t base_offset,
                                     size_t dictionary_size, std::span<uint32_t> out);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_DICTIONARY_INDICES_H_
