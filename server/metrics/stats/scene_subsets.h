// Test subsets of scenes (thesis-notes.md): R20P, a seeded random 20 % sample, and C500, the scenes
// on which a constant-velocity prediction is least realistic; and restricting results to a subset.
//
// SelectRandomScenes(scene_ids, count, seed): `count` ids chosen uniformly without replacement.
// The ids are sorted first, then the first `count` positions of a seeded Fisher-Yates shuffle
// (Xoshiro256StarStar::ForStream(seed, 0), UniformBelow) are taken, so the choice depends only on
// the set of ids and the seed, not on the input order. InvalidArgument on an empty or repeated id
// (naming it), count > number of ids, or 2^32 or more ids.
// SelectR20P(scene_ids, seed): SelectRandomScenes with count = round(n / 5) for n ids, computed
// exactly in integers as floor((n + 2) / 5) (n / 5 is never halfway between two integers).
// SelectC500(cv_scores, count = 500): given each scene's realism meta metric of the
// constant-velocity prediction, the `count` scenes with the lowest score, equal scores broken by
// the smaller scene id; all scenes when count >= their number. InvalidArgument on a non-finite
// score or an empty id (naming the scene).
// All selections return the chosen ids sorted ascending.
// FilterScenes(accumulator, scene_ids): a new accumulator with the rows of `scene_ids` (repeats are
// taken once); InvalidArgument naming an id that the accumulator does not hold.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_SCENE_SUBSETS_H_
#define TRAJBENCH_SERVER_METRICS_STATS_SCENE_SUBSETS_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "server/metrics/stats/metric_accumulator.h"

namespace trajbench::metrics {

inline constexpr size_t kC500Count = 500;

absl::StatusOr<std::vector<std::string>> SelectRandomScenes(std::vector<std::string> scene_ids,
                                                            size_t count, uint64_t seed);

absl::StatusOr<std::vector<std::string>> SelectR20P(std::vector<std::string> scene_ids,
                                                    uint64_t seed);

absl::StatusOr<std::vector<std::string>> SelectC500(const std::map<std::string, double>& cv_scores,
                                                    size_t count = kC500Count);

absl::StatusOr<MetricAccumulator> FilterScenes(const MetricAccumulator& accumulator,
                                               const std::vector<std::string>& scene_ids);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_SCENE_SUBSETS_H_
