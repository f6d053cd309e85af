// ResampledColumnTotals: the resampling engine behind the bootstrap intervals.
//
// `rows` is a row-major matrix of row_count x column_count doubles (one row per scene, e.g. the sum
// and weight of every metric key, zeros where a scene lacks a key). Each of `replicates` replicates
// draws row_count rows uniformly with replacement and the result holds, replicate-major
// (replicates x column_count), the column totals over the drawn rows (a row drawn k times counts
// k times). Replicate r draws from Xoshiro256StarStar::ForStream(seed, r) and sums in row order, so
// the result depends only on (rows, replicates, seed), never on `threads` (worker threads, each
// taking whole replicates).
// InvalidArgument when row_count is 0 or >= 2^32, rows.size() != row_count * column_count,
// column_count is 0, replicates < 1 or threads < 1; ResourceExhausted when the worker threads
// cannot be started.
#ifndef TRAJBENCH_SERVER_METRICS_STATS_RESAMPLED_TOTALS_H_
#define TRAJBENCH_SERVER_METRICS_STATS_RESAMPLED_TOTALS_H_

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "absl/status/statusor.h"

namespace trajbench::metrics {

absl::StatusOr<std::vector<double>> ResampledColumnTotals(std::span<const double> rows,
                                                          size_t row_count, size_t column_count,
                                                          int replicates, uint64_t seed,
                                                          int threads);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_STATS_RESAMPLED_TOTALS_H_
