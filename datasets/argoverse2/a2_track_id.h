// The numeric form of an A2 track_id (RawTrack::numeric_id): the id as a decimal int64 when the
// whole string is one (an optional '-' and digits, no spaces or '+'), else -1 (e.g. "AV").
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_TRACK_ID_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_TRACK_ID_H_

#include <cstdint>
#include <string>

namespace trajbench::argoverse2 {

int64_t A2NumericTrackId(const std::string& track_id);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_TRACK_ID_H_
