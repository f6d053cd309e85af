// The datasets trajbench reads natively.
#ifndef TRAJBENCH_DATASETS_SCENE_DATASET_ID_H_
#define TRAJBENCH_DATASETS_SCENE_DATASET_ID_H_

#include <optional>
#include <string_view>

namespace trajbench::scene {

enum class DatasetId {
  kArgoverse2,  // "a2"
  kWaymo,       // "wo" (Waymo Open Motion)
};

// "a2" or "wo".
std::string_view DatasetIdName(DatasetId id);

// Accepts "a2" / "wo" (also "argoverse2" / "waymo"); nullopt otherwise.
std::optional<DatasetId> ParseDatasetId(std::string_view name);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_DATASET_ID_H_
