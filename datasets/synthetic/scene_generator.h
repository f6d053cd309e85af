// GenerateScene: one synthetic traffic scene as the A2 or WO reader would return it. A scene is a
// road network (road_network.h), its traffic (traffic.h), the map as the domain's dataset stores it
// (a2_native_map.h / wo_native_map.h) and the tracks an ego-mounted sensor observes: an agent is
// observed at a step when it is within DomainConfig::sensing_range of the ego (the ego itself at
// every step), and its observed position is the truth plus white noise from SyntheticNoise
// (synthetic_noise.h; the non-ego covariance is evaluated at the true positions of agent and ego
// and the true ego heading, in the map frame). Headings and velocities get small white noise as
// well (0.01 rad, 0.05 m/s). Unobserved states are all zero (valid = false).
//
// a2: 110 steps (current 49), city name, start / end timestamps, map id; track ids in decimal plus
// "AV" (category unscored, valid at every step); one focal track (valid at every step, moving),
// scored tracks (valid at every step), unscored tracks (valid over the whole history) and track
// fragments (the rest, including tracks the tracker split in two); A2 object types; no box sizes,
// no z. wo: 91 steps (current 10); Track ids and TYPE_* names; the sdc; box sizes and z per state
// (float32 values: heading, velocity and sizes are rounded to float as the file stores them, and
// so are x, y and z, which real WO files store as doubles holding float32 values);
// tracks_to_predict (1-8, sometimes with the sdc, each with a difficulty) and sometimes
// objects_of_interest; in about 85 % of the scenes the first non-sdc target is valid at step 49 and
// the 40 steps after, in the others no target is; one dynamic map state per step.
//
// Deterministic in (options, index): the same inputs give the same scene on every machine. A
// layout that has no valid focal / target candidate is redrawn from the next sub-seed (up to 32
// times, then Internal). InvalidArgument for a negative index or a noise value that is negative or
// not finite. Every scene passes scene::ValidateRawScene.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_SCENE_GENERATOR_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_SCENE_GENERATOR_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/synthetic_noise.h"

namespace trajbench::synthetic {

struct SyntheticOptions {
  Domain domain = Domain::kA2;
  uint64_t seed = 1;
  std::optional<SyntheticNoise> noise;  // default: DefaultNoise(domain)
};

absl::StatusOr<scene::RawScene> GenerateScene(const SyntheticOptions& options, int64_t index);

// A generated scene with what the sensor saw it from, for tests and noise analysis.
struct SceneWithTruth {
  scene::RawScene scene;
  // Per track of `scene`, per step: the noise-free state in the map frame (position, heading,
  // velocity, z as the scene stores it, and the box size, also for A2 whose files have none),
  // valid exactly where the scene's state is valid.
  std::vector<std::vector<scene::RawState>> truth;
  // Per step: the true ego state (also for A2, whose ego track is noisy too).
  std::vector<scene::RawState> ego_truth;
};

// The same scene as GenerateScene(options, index), with its truth.
absl::StatusOr<SceneWithTruth> GenerateSceneWithTruth(const SyntheticOptions& options,
                                                      int64_t index);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_SCENE_GENERATOR_H_
