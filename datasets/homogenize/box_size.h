// The box size (length, width, height) the scorer uses for an agent (thesis notes; the interaction
// and map metrics need one): WO the size at the current step, or, when the agent is invalid there,
// at its last valid history step; A2 (no sizes in the files) argoverse2::A2DefaultBoxSize of the
// native object_type. A negative WO size (bad input) becomes 0.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_BOX_SIZE_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_BOX_SIZE_H_

#include "datasets/homogenize/step_window.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {

// Sets future->length, width, height for `track`, an agent of the scene (one valid history step).
void AssignBoxSize(const scene::RawScene& raw, int track, const StepWindow& window,
                   scene::AgentFuture* future);

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_BOX_SIZE_H_
