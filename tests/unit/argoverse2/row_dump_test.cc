#include "datasets/argoverse2/row_dump.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

ParquetColumn Column(const std::string& name, PhysicalType type, ColumnValues values,
                     std::vector<bool> is_null) {
  ParquetColumn column;
  column.name = name;
  column.physical_type = type;
  column.values = std::move(values);
  column.is_null = std::move(is_null);
  return column;
}

// Expected texts are the README's rules applied by hand (%.17g for doubles).
TEST(CanonicalRowDumpTest, WritesEveryTypeByTheCorpusRules) {
  ParquetTable table;
  table.num_rows = 3;
  table.columns.push_back(Column("b", PhysicalType::kBoolean, std::vector<bool>{true, false, false},
                                 {false, false, true}));
  table.columns.push_back(
      Column("i", PhysicalType::kInt64, std::vector<int64_t>{0, -42, 1234}, {false, false, false}));
  ParquetColumn map_id =
      Column("u", PhysicalType::kInt64, std::vector<int64_t>{-1, 74806, 0}, {false, false, true});
  map_id.converted_type = ConvertedType::kUint64;
  table.columns.push_back(std::move(map_id));
  table.columns.push_back(Column("d", PhysicalType::kDouble,
                                 std::vector<double>{-436.0898832937501, 315986559459579008.0, 0.1},
                                 {false, false, false}));
  table.columns.push_back(Column("e", PhysicalType::kDouble, std::vector<double>{100.0, -0.0, 1e-5},
                                 {false, false, false}));
  table.columns.push_back(Column("s", PhysicalType::kByteArray,
                                 std::vector<std::string>{"austin", "a\\b\tc\nd\re", ""},
                                 {false, false, true}));
  table.columns.push_back(Column("i32", PhysicalType::kInt32,
                                 std::vector<int32_t>{-7, 0, 2147483647}, {false, false, false}));
  EXPECT_EQ(CanonicalRowDump(table),
            "true\t0\t18446744073709551615\t-436.08988329375012\t100\taustin\t-7\n"
            "false\t-42\t74806\t3.1598655945957901e+17\t-0\ta\\\\b\\tc\\nd\\re\t0\n"
            "\\N\t1234\t\\N\t0.10000000000000001\t1.0000000000000001e-05\t\\N\t2147483647\n");
}

TEST(CanonicalRowDumpTest, WritesListCellsInBrackets) {
  ParquetTable table;
  table.num_rows = 4;
  ParquetColumn list =
      Column("x", PhysicalType::kDouble, std::vector<double>{1.5, 0.0, 2.25}, {false, true, false});
  list.is_list = true;
  list.list_offsets = {0, 2, 2, 2, 3};
  list.row_is_null = {false, true, false, false};
  table.columns.push_back(std::move(list));
  table.columns.push_back(Column("k", PhysicalType::kInt64, std::vector<int64_t>{1, 2, 3, 4},
                                 {false, false, false, false}));
  EXPECT_EQ(CanonicalRowDump(table), "[1.5,\\N]\t1\n\\N\t2\n[]\t3\n[2.25]\t4\n");
}

TEST(CanonicalRowDumpTest, DumpsAnEmptyTableAsNothing) {
  ParquetTable table;
  EXPECT_EQ(CanonicalRowDump(table), "");
}

}  // namespace
}  // namespace trajbench::argoverse2
