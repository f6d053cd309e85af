#include "server/metrics/stats/resampled_totals.h"

#include <algorithm>
#include <system_error>
#include <thread>

#include "absl/strings/str_cat.h"
#include "server/metrics/stats/seeded_random.h"

namespace trajbench::metrics {
namespace {

// Replicates that share one pass over the rows: their draw counts (kBlock x row_count) stay in
// cache while the row matrix streams through once per block instead of once per replicate.
constexpr size_t kBlock = 16;

void ResampleBlock(std::span<const double> rows, size_t row_count, size_t column_count,
                   size_t first_replicate, size_t block_size, uint64_t seed,
                   std::vector<uint32_t>& counts, std::vector<double>& totals) {
  counts.assign(block_size * row_count, 0);
  const uint32_t bound = static_cast<uint32_t>(row_count);
  for (size_t b = 0; b < block_size; ++b) {
    Xoshiro256StarStar random = Xoshiro256StarStar::ForStream(seed, first_replicate + b);
    uint32_t* replicate_counts = counts.data() + b * row_count;
    for (size_t draw = 0; draw < row_count; ++draw) ++replicate_counts[random.UniformBelow(bound)];
  }
  double* block_totals = totals.data() + first_replicate * column_count;
  std::fill(block_totals, block_totals + block_size * column_count, 0.0);
  for (size_t row = 0; row < row_count; ++row) {
    const double* values = rows.data() + row * column_count;
    for (size_t b = 0; b < block_size; ++b) {
      const uint32_t count = counts[b * row_count + row];
      if (count == 0) continue;
      const double multiplicity = static_cast<double>(count);
      double* replicate_totals = block_totals + b * column_count;
      for (size_t column = 0; column < column_count; ++column) {
        replicate_totals[column] += multiplicity * values[column];
      }
    }
  }
}

}  // namespace

absl::StatusOr<std::vector<double>> ResampledColumnTotals(std::span<const double> rows,
                                                          size_t row_count, size_t column_count,
                                                          int replicates, uint64_t seed,
                                                          int threads) {
  if (row_count == 0 || row_count >= (size_t{1} << 32)) {
    return absl::InvalidArgumentError(
        absl::StrCat("resampling needs 1 to 2^32 - 1 rows, got ", row_count));
  }
  if (column_count == 0 || rows.size() != row_count * column_count) {
    return absl::InvalidArgumentError(absl::StrCat("resampling matrix has ", rows.size(),
                                                   " values, expected ", row_count, " rows x ",
                                                   column_count, " columns (columns >= 1)"));
  }
  if (replicates < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("bootstrap replicates must be >= 1, got ", replicates));
  }
  if (threads < 1) {
    return absl::InvalidArgumentError(absl::StrCat("threads must be >= 1, got ", threads));
  }
  const size_t replicate_count = static_cast<size_t>(replicates);
  std::vector<double> totals(replicate_count * column_count, 0.0);
  const size_t block_count = (replicate_count + kBlock - 1) / kBlock;
  const size_t worker_count = std::min(static_cast<size_t>(threads), block_count);
  auto work = [&](size_t worker) {
    std::vector<uint32_t> counts;
    for (size_t block = worker; block < block_count; block += worker_count) {
      const size_t first = block * kBlock;
      const size_t size = std::min(kBlock, replicate_count - first);
      ResampleBlock(rows, row_count, column_count, first, size, seed, counts, totals);
    }
  };
  std::vector<std::thread> workers;
  bool started_all = true;
  for (size_t worker = 1; worker < worker_count && started_all; ++worker) {
    try {
      workers.emplace_back(work, worker);
    } catch (const std::system_error&) {
      started_all = false;
    }
  }
  if (started_all) work(0);
  for (std::thread& worker : workers) worker.join();
  if (!started_all) {
    return absl::ResourceExhaustedError(
        absl::StrCat("bootstrap resampling could not start ", worker_count, " threads"));
  }
  return totals;
}

}  // namespace trajbench::metrics
