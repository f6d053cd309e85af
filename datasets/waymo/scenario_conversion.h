// Conversion between a WO Scenario proto and a RawScene (the mapping is defined by the comments of
// datasets/scene/raw_scene.h).
//
// RawSceneFromScenario keeps every track state (also invalid ones, with whatever values they
// carry), the SDC, tracks_to_predict with their difficulty, objects_of_interest, every map feature
// grouped by kind (lanes with boundaries, neighbours, entry / exit lanes and speed limit in m/s;
// road lines, road edges, stop signs, crosswalks, speed bumps, driveways) and the dynamic map
// states. Enum values outside the declared lists keep their wire value (see wire_enum.h). Track
// types map TYPE_VEHICLE / TYPE_PEDESTRIAN / TYPE_CYCLIST / TYPE_OTHER onto the AgentType of the
// same name and everything else onto kUnknown. It fails with InvalidArgument naming the scenario
// and the field when a required piece is missing or inconsistent: no scenario_id, no timestamps, no
// current_time_index, a track without id or with a state count other than the number of
// timestamps, an sdc_track_index or tracks_to_predict index that is not a track index, a map
// feature of no known kind; the result passes scene::ValidateRawScene.
//
// ScenarioFromRawScene is the inverse: for a RawScene made by RawSceneFromScenario,
// RawSceneFromScenario(ScenarioFromRawScene(raw)) == raw. Map features are written by kind
// (lanes, road lines, road edges, stop signs, crosswalks, speed bumps, driveways). Fields with no
// WO home (map_name, A2-only fields) are dropped; track ids are narrowed to int32; the object type
// comes from native_type when it names a Track.ObjectType value or is a decimal number, else from
// the AgentType; a missing ego (-1) leaves sdc_track_index unset.
#ifndef TRAJBENCH_DATASETS_WAYMO_SCENARIO_CONVERSION_H_
#define TRAJBENCH_DATASETS_WAYMO_SCENARIO_CONVERSION_H_

#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {

absl::StatusOr<scene::RawScene> RawSceneFromScenario(const trajbench::waymo::Scenario& scenario);

trajbench::waymo::Scenario ScenarioFromRawScene(const scene::RawScene& raw);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SCENARIO_CONVERSION_H_
