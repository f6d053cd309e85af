// The uncompressed byte form of the two halves of a Scene (the cache's record payloads).
//
// Only valid steps are stored (validity as bitmasks); decoded values at invalid steps are 0.
// Doubles go through EncodeColumn: everything is exact except map geometry, i.e. the polyline
// points and the piece control points of SceneInput::map and of EvaluationMap, which are kept
// to ColumnPrecision::kMillimetre (|error| <= 0.5 mm; exact when the points have at most 3
// decimals, as A2's do). Piece intervals (s0, s1) are exact.
//
// Decoding checks every count against format limits and the bytes left before allocating, so
// that corrupted input fails with absl::DataLossError naming `where`, the offset and the field.
// The decoder does not run scene::ValidateScene; the record layer does.
#ifndef TRAJBENCH_DATASETS_CACHE_SCENE_CODEC_H_
#define TRAJBENCH_DATASETS_CACHE_SCENE_CODEC_H_

#include <string>
#include <string_view>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/scene.h"

namespace trajbench::cache {

// Format limits, far above any real scene.
inline constexpr size_t kMaxIdBytes = 1 << 16;
inline constexpr size_t kMaxSteps = 1 << 16;
inline constexpr size_t kMaxAgentSteps = 1 << 22;  // agents x steps of one half
inline constexpr size_t kMaxControlPoints = 64;    // rows of one BernsteinPiece

// OK when `scene` fits the format limits above (ids, step counts, piece rows); the error names the
// scene id and the field. The encoders below expect a scene that passes this check.
absl::Status CheckEncodable(const scene::Scene& scene);

std::string EncodeSceneInput(const scene::SceneInput& input);
absl::StatusOr<scene::SceneInput> DecodeSceneInput(std::string_view bytes,
                                                   const std::string& where);

std::string EncodeSceneTruth(const scene::SceneTruth& truth);
absl::StatusOr<scene::SceneTruth> DecodeSceneTruth(std::string_view bytes,
                                                   const std::string& where);

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_SCENE_CODEC_H_
