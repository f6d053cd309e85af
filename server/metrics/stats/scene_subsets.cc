#include "server/metrics/stats/scene_subsets.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/metrics/stats/seeded_random.h"

namespace trajbench::metrics {

absl::StatusOr<std::vector<std::string>> SelectRandomScenes(std::vector<std::string> scene_ids,
                                                            size_t count, uint64_t seed) {
  std::sort(scene_ids.begin(), scene_ids.end());
  for (size_t i = 0; i < scene_ids.size(); ++i) {
    if (scene_ids[i].empty()) {
      return absl::InvalidArgumentError("random scene subset: empty scene id");
    }
    if (i > 0 && scene_ids[i] == scene_ids[i - 1]) {
      return absl::InvalidArgumentError(
          absl::StrCat("random scene subset: scene id ", scene_ids[i], " is repeated"));
    }
  }
  if (scene_ids.size() >= (size_t{1} << 32)) {
    return absl::InvalidArgumentError(
        absl::StrCat("random scene subset: too many scenes (", scene_ids.size(), ")"));
  }
  if (count > scene_ids.size()) {
    return absl::InvalidArgumentError(absl::StrCat("random scene subset: cannot choose ", count,
                                                   " of ", scene_ids.size(), " scenes"));
  }
  Xoshiro256StarStar random = Xoshiro256StarStar::ForStream(seed, 0);
  for (size_t i = 0; i < count; ++i) {
    const size_t remaining = scene_ids.size() - i;
    const size_t pick = i + random.UniformBelow(static_cast<uint32_t>(remaining));
    std::swap(scene_ids[i], scene_ids[pick]);
  }
  scene_ids.resize(count);
  std::sort(scene_ids.begin(), scene_ids.end());
  return scene_ids;
}

absl::StatusOr<std::vector<std::string>> SelectR20P(std::vector<std::string> scene_ids,
                                                    uint64_t seed) {
  const size_t count = (scene_ids.size() + 2) / 5;
  return SelectRandomScenes(std::move(scene_ids), count, seed);
}

absl::StatusOr<std::vector<std::string>> SelectC500(const std::map<std::string, double>& cv_scores,
                                                    size_t count) {
  std::vector<std::pair<double, std::string>> ranked;
  ranked.reserve(cv_scores.size());
  for (const auto& [scene_id, score] : cv_scores) {
    if (scene_id.empty()) return absl::InvalidArgumentError("C500: empty scene id");
    if (!std::isfinite(score)) {
      return absl::InvalidArgumentError(
          absl::StrCat("C500: scene ", scene_id, " has a non-finite score (", score, ")"));
    }
    ranked.emplace_back(score, scene_id);
  }
  const size_t chosen = std::min(count, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(chosen),
                    ranked.end());
  std::vector<std::string> scene_ids;
  scene_ids.reserve(chosen);
  for (size_t i = 0; i < chosen; ++i) scene_ids.push_back(std::move(ranked[i].second));
  std::sort(scene_ids.begin(), scene_ids.end());
  return scene_ids;
}

absl::StatusOr<MetricAccumulator> FilterScenes(const MetricAccumulator& accumulator,
                                               const std::vector<std::string>& scene_ids) {
  MetricAccumulator subset;
  for (const std::string& scene_id : scene_ids) {
    const auto row = accumulator.rows().find(scene_id);
    if (row == accumulator.rows().end()) {
      return absl::InvalidArgumentError(
          absl::StrCat("scene subset: scene ", scene_id, " is not among the evaluated scenes"));
    }
    if (subset.Contains(scene_id)) continue;
    TRAJBENCH_RETURN_IF_ERROR(subset.Add(row->second));
  }
  return subset;
}

}  // namespace trajbench::metrics
