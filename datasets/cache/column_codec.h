// Compact encoding of a column of doubles (e.g. the x of every valid history step of a scene).
//
// Lossless columns (ColumnPrecision::kExact) round-trip bit for bit. The encoder picks the first
// representation that is exact for every value:
//   - decimal fixed point with k = 0..6 decimals (A2 map points, stored with 2 decimals),
//   - float32 (WO velocities, headings, box sizes and centre x/y are float32 values),
//   - float64 otherwise.
// Map geometry columns (ColumnPrecision::kMillimetre) are rounded to the nearest multiple of
// 1e-3 m (error <= 0.5e-3 m, about float32's resolution at WO map coordinates of 8 km) unless a
// lossless form with at most 3 decimals exists, in which case they are exact too. Values whose
// magnitude is too large for 1e-3 m fixed point (|v| >= 2^53 * 1e-3), and non-finite values,
// are kept exactly.
// The chosen representation is mapped to integers that preserve the order of the values, then
// delta-coded (order 0, 1 or 2, whichever is shortest, in 64-bit wrap-around arithmetic) and
// written as zigzag varints.
//
// Layout: u8 kind, u8 decimals, u8 delta order, then one varint per value. The value count is not
// stored: the caller knows it from the masks and shapes it has already decoded.
#ifndef TRAJBENCH_DATASETS_CACHE_COLUMN_CODEC_H_
#define TRAJBENCH_DATASETS_CACHE_COLUMN_CODEC_H_

#include <span>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/cache/wire.h"

namespace trajbench::cache {

enum class ColumnPrecision {
  kExact,
  kMillimetre,
};

// The quantum of ColumnPrecision::kMillimetre columns [m].
inline constexpr double kMapQuantumMetres = 1e-3;

void EncodeColumn(std::span<const double> values, ColumnPrecision precision, WireWriter& out);

// Reads `count` values written by EncodeColumn. Errors (truncation, unknown kind, decimals out of
// range) name the reader's `where`, the offset and `field`.
absl::StatusOr<std::vector<double>> DecodeColumn(size_t count, WireReader& in, const char* field);

}  // namespace trajbench::cache

#endif  // TRAJBENCH_DATASETS_CACHE_COLUMN_CODEC_H_
