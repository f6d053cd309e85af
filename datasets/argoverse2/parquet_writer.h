// Writes a ParquetTable (parquet_table.h) as a Parquet file that ParseParquet reads back into an
// equal table (all fields but `source`). Used by the tests and by the synthetic data generator.
//
// Layout: "PAR1", one row group with one column chunk per column in table order, each chunk a
// single DATA_PAGE (v1) of PLAIN values, then the FileMetaData (version 1, root schema element
// "schema", created_by from the options), its 4-byte little-endian length and "PAR1". Levels are
// RLE / bit-packed hybrid runs behind a 4-byte length prefix: repetition levels for LIST columns,
// definition levels for every column that is not REQUIRED all the way down; only non-null slots
// carry a value. A flat column becomes one leaf <name>; a LIST column becomes the standard 3-level
// `<repetition> group <name> (LIST) { repeated group list { optional <type> element; } }`, the
// column's converted_type going to the leaf. The page payload is compressed with the options'
// codec (UNCOMPRESSED or SNAPPY).
//
// The table is validated first and an invalid one fails with InvalidArgument naming the source
// and the column: a negative num_rows, no column at all, an empty or duplicate column name, a
// physical type without a matching `values` alternative (INT96 and FIXED_LEN_BYTE_ARRAY are not
// written), a top-level REPEATED field, is_null or values of another size than the slots, a flat
// column without num_rows slots or with list fields, a LIST column whose list_offsets are not
// num_rows + 1 non-decreasing offsets from 0 to the slot count or whose row_is_null has not
// num_rows entries, a null list with slots, and nulls (rows, lists or, for flat columns, slots) in
// a REQUIRED column. A page or size that does not fit Parquet's 32-bit fields fails too.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_WRITER_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_WRITER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/argoverse2/parquet_table.h"
#include "datasets/argoverse2/parquet_types.h"

namespace trajbench::argoverse2 {

struct ParquetWriteOptions {
  CompressionCodec codec = CompressionCodec::kSnappy;  // kUncompressed or kSnappy
  std::string created_by = "trajbench";
};

// The whole file as bytes.
absl::StatusOr<std::vector<uint8_t>> EncodeParquet(const ParquetTable& table,
                                                   const ParquetWriteOptions& options = {});

// EncodeParquet written to `path` (created or truncated); errors name the path.
absl::Status WriteParquetFile(const ParquetTable& table, const std::string& path,
                              const ParquetWriteOptions& options = {});

// Column builders: one entry per row, nullopt = null. The column is OPTIONAL unless `required`;
// a required column given a null is built as is and rejected by EncodeParquet. Strings are
// BYTE_ARRAY with converted type UTF8; MakeUint64Column is INT64 with converted type UINT_64,
// keeping the 64 bits in int64_t.
ParquetColumn MakeStringColumn(std::string name, std::vector<std::optional<std::string>> rows,
                               bool required = false);
ParquetColumn MakeDoubleColumn(std::string name, std::vector<std::optional<double>> rows,
                               bool required = false);
ParquetColumn MakeInt64Column(std::string name, std::vector<std::optional<int64_t>> rows,
                              bool required = false);
ParquetColumn MakeUint64Column(std::string name, std::vector<std::optional<uint64_t>> rows,
                               bool required = false);
ParquetColumn MakeBoolColumn(std::string name, std::vector<std::optional<bool>> rows,
                             bool required = false);
// An OPTIONAL LIST<DOUBLE> column of non-null lists of non-null elements.
ParquetColumn MakeDoubleListColumn(std::string name, std::vector<std::vector<double>> rows);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_PARQUET_WRITER_H_
