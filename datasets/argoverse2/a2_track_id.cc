#include "datasets/argoverse2/a2_track_id.h"

#include <charconv>
#include <system_error>

namespace trajbench::argoverse2 {

int64_t A2NumericTrackId(const std::string& track_id) {
  int64_t value = 0;
  const char* const end = track_id.data() + track_id.size();
  const auto [stop, error] = std::from_chars(track_id.data(), end, value);
  if (track_id.empty() || error != std::errc() || stop != end) return -1;
  return value;
}

}  // namespace trajbench::argoverse2
