#include "datasets/homogenize/box_size.h"

#include <algorithm>

#include "datasets/argoverse2/a2_box_sizes.h"

namespace trajbench::homogenize {

void AssignBoxSize(const scene::RawScene& raw, int track, const StepWindow& window,
                   scene::AgentFuture* future) {
  const scene::RawTrack& raw_track = raw.tracks[track];
  if (raw.dataset == scene::DatasetId::kArgoverse2) {
    const argoverse2::BoxSize box = argoverse2::A2DefaultBoxSize(raw_track.native_type);
    future->length = box.length;
    future->width = box.width;
    future->height = box.height;
    return;
  }
  for (int step = window.current_step; step >= 0; --step) {
    const scene::RawState& state = raw_track.states[step];
    if (state.valid) {
      future->length = std::max(state.length, 0.0);
      future->width = std::max(state.width, 0.0);
      future->height = std::max(state.height, 0.0);
      return;
    }
  }
}

}  // namespace trajbench::homogenize
