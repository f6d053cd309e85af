// The canonical text dump of a decoded Parquet table, whose SHA-256 is the corpus' row_sha256
// (/work/shared/data/parquet/README.md, "Canonical row dump").
//
// One line per row in table order, each ending with LF; fields in column order separated by TAB.
// A null is `\N`. BOOLEAN: `true` / `false`. INT32 / INT64: signed decimal, except converted type
// UINT_64 (and UINT_32 for INT32), whose bits are printed as an unsigned decimal. DOUBLE and FLOAT
// (widened to double): std::to_chars general format with 17 significant digits, which is glibc's
// `%.17g`. BYTE_ARRAY: the raw bytes with `\` written `\\`, TAB `\t`, LF `\n` and CR `\r`.
// A LIST cell (not part of the corpus) is `\N` for a null list, else `[v1,v2,...]` (`[]` when
// empty) with every element written by the rules above, `\N` for a null element.
// `table` must be consistent as ParseParquet builds it (slot and offset counts as in
// parquet_table.h); a table always dumps, there is no error case.
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_ROW_DUMP_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_ROW_DUMP_H_

#include <string>

#include "datasets/argoverse2/parquet_table.h"

namespace trajbench::argoverse2 {

std::string CanonicalRowDump(const ParquetTable& table);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_ROW_DUMP_H_
