#include "datasets/homogenize/target_selection.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_replace.h"

namespace trajbench::homogenize {
namespace {

bool ValidAt(const scene::RawTrack& track, int step) { return track.states[step].valid; }

bool FullyObserved(const scene::RawTrack& track, const StepWindow& window) {
  for (int step = window.current_step; step < window.num_steps(); ++step) {
    if (!ValidAt(track, step)) return false;
  }
  return true;
}

std::string NoTargetReason(Task task) {
  return absl::StrCat("no_valid_", absl::StrReplaceAll(TaskName(task), {{"-", "_"}}), "_target");
}

std::vector<int> MarginalCandidates(const scene::RawScene& raw, DecisionCounts* decisions) {
  std::vector<int> candidates;
  if (raw.dataset == scene::DatasetId::kArgoverse2) {
    if (raw.focal_track_index < 0) {
      ++(*decisions)["target.missing_focal_track"];
    } else {
      candidates.push_back(raw.focal_track_index);
    }
    return candidates;
  }
  for (const scene::RawRequiredPrediction& required : raw.tracks_to_predict) {
    if (required.track_index == raw.ego_track_index) {
      ++(*decisions)["target.skipped_ego"];
      continue;
    }
    candidates.push_back(required.track_index);
  }
  return candidates;
}

}  // namespace

TargetChoice ChooseTargets(const scene::RawScene& raw, Task task, const StepWindow& window,
                           DecisionCounts* decisions) {
  TargetChoice choice;
  if (task == Task::kMarginal) {
    for (int track : MarginalCandidates(raw, decisions)) {
      if (FullyObserved(raw.tracks[track], window)) {
        choice.tracks.push_back(track);
        break;
      }
      ++(*decisions)["target.skipped_not_fully_observed"];
    }
  } else {
    for (int track : scene::ScoredTrackIndices(raw)) {
      if (std::find(choice.tracks.begin(), choice.tracks.end(), track) != choice.tracks.end()) {
        ++(*decisions)["target.skipped_repeated"];
      } else if (!ValidAt(raw.tracks[track], window.current_step)) {
        ++(*decisions)["target.skipped_invalid_at_current"];
      } else {
        choice.tracks.push_back(track);
      }
    }
  }
  if (choice.tracks.empty()) choice.drop_reason = NoTargetReason(task);
  return choice;
}

}  // namespace trajbench::homogenize
