// The flat scene: one contiguous byte buffer holding every array of a trajbench_scene_input
// (plugins/sdk/trajbench/plugin.h), so that a scene can be handed to a plugin in another process
// through shared memory.
//
// Layout: a FlatSceneHeader (counts, dt, and the offset and byte size of every section) followed
// by the sections, each starting at a multiple of 8 bytes from the buffer start. The buffer itself
// must start at an 8-byte aligned address.
//
// FlattenScene writes a buffer from a SceneInput: agents without a history curve get present = 0
// and zero interval and control points; a history curve of another degree than 5 or a map piece of
// another degree than 3 is an InvalidArgument naming the scene and the agent or map element.
//
// ViewFlatScene fills a trajbench_scene_input whose pointers point into a buffer (possibly written
// by another process at another address). It trusts nothing: every count, offset and size is
// checked against the buffer length and against each other, offsets arrays are checked to be
// monotone and in range, target indices in range and the scene id NUL-terminated; anything else is
// an InvalidArgument, never an out-of-bounds read.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_SCENE_VIEW_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_SCENE_VIEW_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/status.h"
#include "datasets/scene/scene.h"
#include "trajbench/plugin.h"

namespace trajbench::plugin_host {

enum FlatSection : int {
  kSceneIdSection,
  kPositionsSection,
  kVelocitiesSection,
  kHeadingsSection,
  kValidSection,
  kAgentTypesSection,
  kAgentIdsSection,
  kHistoryPresentSection,
  kHistoryIntervalSection,
  kHistoryControlPointsSection,
  kTargetsSection,
  kMapIdsSection,
  kMapTypesSection,
  kMapPointOffsetsSection,
  kMapPointsSection,
  kMapPieceOffsetsSection,
  kMapPieceIntervalsSection,
  kMapPieceControlPointsSection,
  kNumFlatSections,
};

inline constexpr uint64_t kFlatSceneMagic = 0x31454e4543534254ULL;  // "TBSCENE1"

struct FlatSceneHeader {
  uint64_t magic = kFlatSceneMagic;
  uint64_t total_bytes = 0;
  double dt = 0.0;
  int32_t source_dataset = 0;
  int32_t num_agents = 0;
  int32_t num_history_steps = 0;
  int32_t history_curve_degree = 0;
  int32_t num_targets = 0;
  int32_t num_map_elements = 0;
  int32_t num_map_points = 0;
  int32_t num_map_pieces = 0;
  int32_t map_piece_degree = 0;
  int32_t reserved = 0;
  uint64_t section_offset[kNumFlatSections] = {};
  uint64_t section_bytes[kNumFlatSections] = {};
};

// Replaces *buffer (its capacity is reused) with the flat form of `input`.
absl::Status FlattenScene(const scene::SceneInput& input, std::vector<uint8_t>* buffer);

// Points *view into `buffer` after checking it (see the file comment).
absl::Status ViewFlatScene(std::span<const uint8_t> buffer, trajbench_scene_input* view);

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_SCENE_VIEW_H_
