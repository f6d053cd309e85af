// scene::RawScene -> an A2 scenario directory that ReadA2ScenarioDir reads back into an equal
// scene.
//
// WriteA2ScenarioDir creates out_dir/<scenario_id>/ (and out_dir when needed) holding
// scenario_<scenario_id>.parquet — the 18 A2 columns (a2_scenario_reader.h) in the av2 order, all
// OPTIONAL, SNAPPY, one row per valid state, rows ordered by track then timestep, map_id / slice_id
// null throughout when absent — and log_map_archive_<scenario_id>.json (EncodeA2MapJson).
//
// Only a scene the reader can give back is written; anything else fails with InvalidArgument
// naming the scenario, track and step: dataset A2, a scenario_id usable as a file name (not empty,
// ".", "..", no '/' or NUL), scene::ValidateRawScene ok, current_step kA2CurrentStep, at most
// kA2MaxTimestamps steps, timestamps_seconds equal to A2TimestampsSeconds(a2.start_timestamp_ns,
// a2.end_timestamp_ns, steps), a focal track, the ego track being the "AV" track (or -1 without
// one), no WO-only fields (tracks_to_predict, objects_of_interest, dynamic_map_states), every
// track with an a2_category, numeric_id == A2NumericTrackId(native_id), type ==
// A2AgentType(native_type), at least one valid state, z and box sizes 0 in valid states and
// invalid states all zero, and a map that passes CheckA2MapEncodable. File errors name the path.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_WRITER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_WRITER_H_

#include <string>

#include "absl/status/status.h"
#include "datasets/argoverse2/parquet_table.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::argoverse2 {

// Ok when the scene can be written (the conditions above).
absl::Status CheckA2Writable(const scene::RawScene& scene);

// The scenario table of the scene (no checks; CheckA2Writable first).
ParquetTable A2TableFromRawScene(const scene::RawScene& scene);

absl::Status WriteA2ScenarioDir(const scene::RawScene& scene, const std::string& out_dir);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_SCENARIO_WRITER_H_
