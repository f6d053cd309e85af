// Reads a whole regular file into memory when it is at most `max_bytes` long. The size is checked
// before anything is allocated: a larger file is ResourceExhausted, a missing or unreadable one
// carries the errno-derived code; every message names the path.
#ifndef TRAJBENCH_DATASETS_WAYMO_BOUNDED_FILE_H_
#define TRAJBENCH_DATASETS_WAYMO_BOUNDED_FILE_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace trajbench::waymo {

absl::StatusOr<std::string> ReadBoundedFile(const std::string& path, uint64_t max_bytes);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_BOUNDED_FILE_H_
