#include "datasets/scene/dataset_id.h"

namespace trajbench::scene {

std::string_view DatasetIdName(DatasetId id) { return id == DatasetId::kArgoverse2 ? "a2" : "wo"; }

std::optional<DatasetId> ParseDatasetId(std::string_view name) {
  if (name == "a2" || name == "argoverse2") return DatasetId::kArgoverse2;
  if (name == "wo" || name == "waymo") return DatasetId::kWaymo;
  return std::nullopt;
}

}  // namespace trajbench::scene
