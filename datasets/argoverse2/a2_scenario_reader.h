// A2 scenario (scenario_<id>.parquet + log_map_archive_<id>.json) -> scene::RawScene.
//
// The parquet table is long format, one row per (track, timestep) where the track is present.
// Tracks appear in the order of their first row; each has one state per timestamp, valid where a
// row exists (x, y, heading, vx, vy from the row; z and box sizes 0), invalid and zero elsewhere.
// native_type is object_type verbatim and type its mapping (a2_agent_type.h); a2_category is
// object_category; numeric_id is track_id as a decimal integer or -1. The ego track is "AV" (-1
// when absent), the focal track is focal_track_id (which must name a track); map_name is city;
// timestamps_seconds = linspace(start_timestamp, end_timestamp, num_timestamps) / 1e9 (numpy's
// linspace: start + i * step, the last one exactly end); current_step = kA2CurrentStep; a2 holds
// the two timestamps as stored and the optional columns map_id / slice_id (nullopt when the
// column is absent or null throughout).
//
// Errors name the source, the scenario, the row and the column: a missing column or one of
// another type, a null in a required value, a per-scenario column (scenario_id, start_timestamp,
// end_timestamp, num_timestamps, focal_track_id, city, map_id, slice_id) that varies, a per-track
// column (object_type, object_category) that varies within a track, a timestep outside
// [0, num_timestamps), a duplicate (track_id, timestep), observed != (timestep <= kA2CurrentStep),
// num_timestamps outside [1, kA2MaxTimestamps], more than kA2MaxStates track states in all, no
// rows. The scene finally passes scene::ValidateRawScene.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_READER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_READER_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_table.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::argoverse2 {

inline constexpr int kA2CurrentStep = 49;
inline constexpr int64_t kA2MaxTimestamps = 10'000;
inline constexpr int64_t kA2MaxStates = int64_t{1} << 22;

// The scene of a decoded scenario table with its (already parsed) map.
absl::StatusOr<scene::RawScene> RawSceneFromA2Table(const ParquetTable& table, scene::RawMap map);

// Reads the scenario parquet and the map JSON at the given paths.
absl::StatusOr<scene::RawScene> ReadA2Scenario(const std::string& parquet_path,
                                               const std::string& map_path);

// Reads the scenario in `dir`, which must hold exactly one scenario_<id>.parquet and one
// log_map_archive_<id>.json with the same <id>, equal to the table's scenario_id.
absl::StatusOr<scene::RawScene> ReadA2ScenarioDir(const std::string& dir);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_READER_H_
