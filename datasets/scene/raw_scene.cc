#include "datasets/scene/raw_scene.h"

#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"

namespace trajbench::scene {
namespace {

absl::Status Invalid(const RawScene& scene, absl::string_view what) {
  return absl::InvalidArgumentError(absl::StrCat("scenario '", scene.scenario_id, "' (",
                                                 std::string(DatasetIdName(scene.dataset)),
                                                 "): ", what));
}

// The name of the first non-finite value of a state, or empty if all are finite.
absl::string_view FirstNonFinite(const RawState& state) {
  const std::pair<absl::string_view, double> values[] = {
      {"x", state.x},           {"y", state.y},
      {"z", state.z},           {"heading", state.heading},
      {"vx", state.vx},         {"vy", state.vy},
      {"length", state.length}, {"width", state.width},
      {"height", state.height},
  };
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) return name;
  }
  return {};
}

absl::Status ValidateTrackIndex(const RawScene& scene, absl::string_view field, int index,
                                bool allow_absent) {
  if (allow_absent && index == -1) return absl::OkStatus();
  if (index < 0 || index >= static_cast<int>(scene.tracks.size())) {
    return Invalid(scene,
                   absl::StrCat(field, " ", index, " is not a track index (", scene.tracks.size(),
                                " tracks", allow_absent ? ", -1 for none)" : ")"));
  }
  return absl::OkStatus();
}

}  // namespace

std::vector<int> ScoredTrackIndices(const RawScene& scene) {
  std::vector<int> indices;
  if (scene.dataset == DatasetId::kWaymo) {
    for (const RawRequiredPrediction& required : scene.tracks_to_predict) {
      indices.push_back(required.track_index);
    }
    return indices;
  }
  for (int i = 0; i < static_cast<int>(scene.tracks.size()); ++i) {
    const std::optional<A2TrackCategory>& category = scene.tracks[i].a2_category;
    if (category == A2TrackCategory::kScoredTrack || category == A2TrackCategory::kFocalTrack) {
      indices.push_back(i);
    }
  }
  return indices;
}

absl::Status ValidateRawScene(const RawScene& scene) {
  const std::vector<double>& times = scene.timestamps_seconds;
  if (times.empty()) return Invalid(scene, "no timestamps");
  for (size_t t = 0; t < times.size(); ++t) {
    if (!std::isfinite(times[t])) {
      return Invalid(scene, absl::StrCat("timestamp of step ", t, " is ", times[t]));
    }
    if (t > 0 && times[t] <= times[t - 1]) {
      return Invalid(scene, absl::StrCat("timestamps not strictly increasing at step ", t, ": ",
                                         times[t - 1], " then ", times[t]));
    }
  }
  const int num_steps = static_cast<int>(times.size());
  if (scene.current_step < 0 || scene.current_step >= num_steps) {
    return Invalid(scene, absl::StrCat("current_step ", scene.current_step, " is not in [0, ",
                                       num_steps, ")"));
  }
  std::unordered_set<std::string> native_ids;
  for (size_t i = 0; i < scene.tracks.size(); ++i) {
    const RawTrack& track = scene.tracks[i];
    if (!native_ids.insert(track.native_id).second) {
      return Invalid(scene, absl::StrCat("track ", i, " repeats the id '", track.native_id, "'"));
    }
    if (track.states.size() != times.size()) {
      return Invalid(scene, absl::StrCat("track ", i, " (id '", track.native_id, "') has ",
                                         track.states.size(), " states, expected ", num_steps,
                                         " (one per timestamp)"));
    }
    for (size_t t = 0; t < track.states.size(); ++t) {
      if (!track.states[t].valid) continue;
      const absl::string_view field = FirstNonFinite(track.states[t]);
      if (!field.empty()) {
        return Invalid(scene, absl::StrCat("track ", i, " (id '", track.native_id, "') step ", t,
                                           ": valid state with non-finite ", field));
      }
    }
  }
  if (absl::Status status = ValidateTrackIndex(scene, "ego_track_index", scene.ego_track_index,
                                               /*allow_absent=*/true);
      !status.ok()) {
    return status;
  }
  if (absl::Status status = ValidateTrackIndex(scene, "focal_track_index", scene.focal_track_index,
                                               /*allow_absent=*/true);
      !status.ok()) {
    return status;
  }
  for (size_t i = 0; i < scene.tracks_to_predict.size(); ++i) {
    if (absl::Status status =
            ValidateTrackIndex(scene, absl::StrCat("tracks_to_predict[", i, "].track_index"),
                               scene.tracks_to_predict[i].track_index, /*allow_absent=*/false);
        !status.ok()) {
      return status;
    }
  }
  if (!scene.dynamic_map_states.empty() && scene.dynamic_map_states.size() != times.size()) {
    return Invalid(
        scene, absl::StrCat(scene.dynamic_map_states.size(), " dynamic map states, expected 0 or ",
                            num_steps, " (one per timestamp)"));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::scene
