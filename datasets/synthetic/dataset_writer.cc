#include "datasets/synthetic/dataset_writer.h"

#include <filesystem>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "datasets/argoverse2/a2_scenario_writer.h"
#include "datasets/waymo/scenario_file.h"

namespace trajbench::synthetic {
namespace {

absl::StatusOr<scene::RawScene> Generate(const SyntheticOptions& options, int64_t index) {
  absl::StatusOr<scene::RawScene> scene = GenerateScene(options, index);
  if (!scene.ok()) {
    return absl::Status(scene.status().code(),
                        absl::StrCat("synthetic ", DomainName(options.domain), " scene ", index,
                                     ": ", std::string(scene.status().message())));
  }
  return scene;
}

}  // namespace

std::string WoShardName(int64_t k, int64_t n) {
  return absl::StrFormat("validation.tfrecord-%05d-of-%05d", k, n);
}

absl::Status WriteSyntheticDataset(const SyntheticOptions& options, int64_t num_scenes,
                                   const std::string& out_dir,
                                   const std::function<void(int64_t, int64_t)>& progress) {
  if (num_scenes < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("number of synthetic scenes must be >= 0, got ", num_scenes));
  }
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("cannot create directory ", out_dir, ": ", error.message()));
  }
  if (options.domain == Domain::kA2) {
    for (int64_t i = 0; i < num_scenes; ++i) {
      absl::StatusOr<scene::RawScene> scene = Generate(options, i);
      if (!scene.ok()) return scene.status();
      if (absl::Status status = argoverse2::WriteA2ScenarioDir(*scene, out_dir); !status.ok()) {
        return status;
      }
      if (progress) progress(i + 1, num_scenes);
    }
    return absl::OkStatus();
  }
  const int64_t shards = (num_scenes + kWoScenesPerShard - 1) / kWoScenesPerShard;
  for (int64_t k = 0; k < shards; ++k) {
    std::vector<scene::RawScene> scenes;
    const int64_t end = std::min(num_scenes, (k + 1) * kWoScenesPerShard);
    for (int64_t i = k * kWoScenesPerShard; i < end; ++i) {
      absl::StatusOr<scene::RawScene> scene = Generate(options, i);
      if (!scene.ok()) return scene.status();
      scenes.push_back(*std::move(scene));
      if (progress) progress(i + 1, num_scenes);
    }
    const std::string path = (std::filesystem::path(out_dir) / WoShardName(k, shards)).string();
    if (absl::Status status = waymo::WriteWoScenarioFile(scenes, path); !status.ok()) {
      return status;
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::synthetic
