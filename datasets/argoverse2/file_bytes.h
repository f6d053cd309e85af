// Reads a whole file into memory; errors name the path.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_FILE_BYTES_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_FILE_BYTES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::argoverse2 {

absl::StatusOr<std::vector<uint8_t>> ReadFileBytes(const std::string& path);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_FILE_BYTES_H_
