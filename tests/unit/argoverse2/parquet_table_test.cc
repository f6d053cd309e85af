#include "datasets/argoverse2/parquet_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "datasets/argoverse2/file_bytes.h"
#include "datasets/argoverse2/row_dump.h"
#include "datasets/argoverse2/sha256.h"

namespace trajbench::argoverse2 {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const fs::path kCorpus = "../shared/data/parquet";
const fs::path kRealA2 =
    "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151/"
    "scenario_0a1e6f0a-1817-4a98-b02e-db8c9327d151.parquet";
// The README's reference hash of the real A2 file's canonical dump.
constexpr char kRealA2Sha256[] = "afb3736eb7511bcc7b0034acb0c144e4216e63d51abd3ad4f00400ef8a265890";

std::string TypeName(const ParquetColumn& column) {
  std::string name = PhysicalTypeName(column.physical_type);
  if (column.converted_type.has_value()) name += "/" + ConvertedTypeName(*column.converted_type);
  return name;
}

// The value of one non-null slot as the expected.json writes it.
nlohmann::json SlotJson(const ParquetColumn& column, size_t slot) {
  if (column.is_null[slot]) return nullptr;
  return std::visit(
      [&](const auto& values) -> nlohmann::json {
        using T = typename std::decay_t<decltype(values)>::value_type;
        if constexpr (std::is_same_v<T, bool>) {
          return static_cast<bool>(values[slot]);
        } else {
          return values[slot];
        }
      },
      column.values);
}

// Compares one column with expected.json's columns.<name> (nulls, sum, first / last 3).
void ExpectColumnMatches(const ParquetColumn& column, const nlohmann::json& expected) {
  SCOPED_TRACE(column.name);
  EXPECT_EQ(TypeName(column), expected["type"].get<std::string>());
  EXPECT_EQ(RepetitionName(column.repetition), expected["repetition"].get<std::string>());
  EXPECT_FALSE(column.is_list);
  const size_t slots = column.is_null.size();
  int64_t nulls = 0;
  for (const bool null : column.is_null) nulls += null ? 1 : 0;
  EXPECT_EQ(nulls, expected["nulls"].get<int64_t>());
  std::visit(
      [&](const auto& values) {
        using T = typename std::decay_t<decltype(values)>::value_type;
        ASSERT_EQ(values.size(), slots);
        if constexpr (std::is_same_v<T, double>) {
          double sum = 0.0;
          for (size_t i = 0; i < slots; ++i) {
            if (!column.is_null[i]) sum += values[i];
          }
          const double want = expected["sum"].get<double>();
          EXPECT_NEAR(sum, want, 1e-12 * std::abs(want));
        } else if constexpr (std::is_same_v<T, std::string>) {
          int64_t bytes = 0;
          for (size_t i = 0; i < slots; ++i) {
            if (!column.is_null[i]) bytes += static_cast<int64_t>(values[i].size());
          }
          EXPECT_EQ(bytes, expected["sum"].get<int64_t>());
        } else if constexpr (std::is_same_v<T, bool>) {
          int64_t trues = 0;
          for (size_t i = 0; i < slots; ++i) trues += !column.is_null[i] && values[i] ? 1 : 0;
          EXPECT_EQ(trues, expected["sum"].get<int64_t>());
        } else if constexpr (std::is_same_v<T, int64_t>) {
          int64_t sum = 0;
          for (size_t i = 0; i < slots; ++i) {
            if (!column.is_null[i]) sum += values[i];
          }
          EXPECT_EQ(sum, expected["sum"].get<int64_t>());
        } else {
          ADD_FAILURE() << "unexpected value type";
        }
      },
      column.values);
  ASSERT_GE(slots, 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(SlotJson(column, i), expected["first"][i]) << "first " << i;
    EXPECT_EQ(SlotJson(column, slots - 3 + i), expected["last"][i]) << "last " << i;
  }
}

TEST(ReadParquetFileCorpusTest, MatchesEveryExpectedJson) {
  if (!fs::exists(kCorpus)) GTEST_SKIP() << kCorpus << " is absent";
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().extension() != ".parquet") continue;
    ++files;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    fs::path json_path = entry.path();
    json_path.replace_extension(".expected.json");
    std::ifstream json_in(json_path);
    ASSERT_TRUE(json_in);
    const nlohmann::json expected = nlohmann::json::parse(json_in);

    absl::StatusOr<ParquetTable> table = ReadParquetFile(path);
    ASSERT_TRUE(table.ok()) << table.status();
    EXPECT_EQ(table->source, path);
    EXPECT_EQ(table->num_rows, expected["num_rows"].get<int64_t>());
    const nlohmann::json& order = expected["column_order"];
    ASSERT_EQ(table->columns.size(), order.size());
    for (size_t c = 0; c < order.size(); ++c) {
      const ParquetColumn& column = table->columns[c];
      EXPECT_EQ(column.name, order[c].get<std::string>());
      EXPECT_EQ(column.is_null.size(), static_cast<size_t>(table->num_rows));
      ExpectColumnMatches(column, expected["columns"][column.name]);
    }
    EXPECT_EQ(Sha256Hex(CanonicalRowDump(*table)), expected["row_sha256"].get<std::string>());
  }
  EXPECT_GE(files, 9);
}

TEST(ReadParquetFileRealA2Test, DumpsToTheReferenceHash) {
  if (!fs::exists(kRealA2)) GTEST_SKIP() << kRealA2 << " is absent";
  absl::StatusOr<ParquetTable> table = ReadParquetFile(kRealA2.string());
  ASSERT_TRUE(table.ok()) << table.status();
  EXPECT_EQ(table->num_rows, 2434);
  ASSERT_EQ(table->columns.size(), 18u);
  const std::string dump = CanonicalRowDump(*table);
  // The README's first line of the dump.
  const std::string first_line =
      "true\t138902\tvehicle\t0\t0\t-436.08988329375012\t1311.1898651654426\t1.9238037325219834\t"
      "-0.72359870824572958\t2.3575063810512873\t0a1e6f0a-1817-4a98-b02e-db8c9327d151\t"
      "3.1598655945957901e+17\t3.1598657035957901e+17\t110\t138951\taustin\t74806\t"
      "7bef7e1f-8c90-4ba5-b39e-b3f134aa5bbe\n";
  EXPECT_EQ(dump.substr(0, first_line.size()), first_line);
  EXPECT_EQ(Sha256Hex(dump), kRealA2Sha256);
}

TEST(ReadParquetFileMalformedTest, RejectsEveryFileNamingIt) {
  const fs::path dir = kCorpus / "malformed";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".parquet") continue;
    ++files;
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    absl::StatusOr<ParquetTable> table = ReadParquetFile(path);
    ASSERT_FALSE(table.ok());
    EXPECT_THAT(std::string(table.status().message()), HasSubstr(entry.path().filename().string()));
  }
  EXPECT_EQ(files, 17);
}

TEST(ReadParquetFileTest, MissingFileFails) {
  absl::StatusOr<ParquetTable> table = ReadParquetFile("no/such/file.parquet");
  ASSERT_FALSE(table.ok());
  EXPECT_THAT(std::string(table.status().message()), HasSubstr("no/such/file.parquet"));
}

TEST(ParseParquetTest, EmptyInputFailsNamingTheSource) {
  absl::StatusOr<ParquetTable> table = ParseParquet({}, "bytes-from-test");
  ASSERT_FALSE(table.ok());
  EXPECT_THAT(std::string(table.status().message()), HasSubstr("bytes-from-test"));
}

// Single-byte corruptions anywhere in the file must give either an error or a table whose
// columns are consistent (under the sanitizer build: no out-of-bounds access either).
TEST(ParseParquetTest, SurvivesCorruptedBytes) {
  for (const char* name :
       {"a2_pw_uncompressed_plain_v1.parquet", "a2_pw_snappy_dict_v2_rg500_nullsA.parquet",
        "a2_pw_uncompressed_dictfallback_v1_rg500_smallpages_nullsB.parquet"}) {
    const fs::path path = kCorpus / name;
    if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
    SCOPED_TRACE(name);
    absl::StatusOr<std::vector<uint8_t>> bytes = ReadFileBytes(path.string());
    ASSERT_TRUE(bytes.ok()) << bytes.status();
    std::mt19937 rng(12345);
    std::uniform_int_distribution<size_t> position(0, bytes->size() - 1);
    std::uniform_int_distribution<int> value(0, 255);
    int rejected = 0;
    for (int trial = 0; trial < 150; ++trial) {
      std::vector<uint8_t> corrupt = *bytes;
      const size_t at = position(rng);
      corrupt[at] = static_cast<uint8_t>(value(rng));
      absl::StatusOr<ParquetTable> table = ParseParquet(corrupt, "corrupt");
      if (!table.ok()) {
        ++rejected;
        EXPECT_THAT(std::string(table.status().message()), HasSubstr("corrupt")) << at;
        continue;
      }
      for (const ParquetColumn& column : table->columns) {
        const size_t slots = std::visit([](const auto& v) { return v.size(); }, column.values);
        EXPECT_EQ(slots, column.is_null.size()) << at;
        if (!column.is_list) {
          EXPECT_EQ(slots, static_cast<size_t>(table->num_rows)) << at;
        }
      }
    }
    EXPECT_GT(rejected, 0);
  }
}

ParquetTable AccessorTable() {
  ParquetTable table;
  table.source = "hand-built";
  table.num_rows = 2;
  auto add = [&](const std::string& name, PhysicalType type, ColumnValues values) {
    ParquetColumn column;
    column.name = name;
    column.physical_type = type;
    column.values = std::move(values);
    column.is_null = {false, true};
    table.columns.push_back(std::move(column));
  };
  add("s", PhysicalType::kByteArray, std::vector<std::string>{"a", ""});
  add("d", PhysicalType::kDouble, std::vector<double>{2.5, 0.0});
  add("f", PhysicalType::kFloat, std::vector<float>{0.25f, 0.0f});
  add("i64", PhysicalType::kInt64, std::vector<int64_t>{-3, 0});
  add("i32", PhysicalType::kInt32, std::vector<int32_t>{-4, 0});
  add("b", PhysicalType::kBoolean, std::vector<bool>{true, false});
  ParquetColumn list;
  list.name = "l";
  list.physical_type = PhysicalType::kDouble;
  list.is_list = true;
  list.values = std::vector<double>{1.0};
  list.is_null = {false};
  list.list_offsets = {0, 1, 1};
  list.row_is_null = {false, true};
  table.columns.push_back(std::move(list));
  return table;
}

TEST(TypedColumnTest, ReturnsValuesWithNulls) {
  const ParquetTable table = AccessorTable();
  EXPECT_EQ(table.Find("d"), &table.columns[1]);
  EXPECT_EQ(table.Find("nope"), nullptr);
  absl::StatusOr<std::vector<std::optional<std::string>>> s = StringColumn(table, "s");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_THAT(*s, ElementsAre(std::optional<std::string>("a"), std::nullopt));
  absl::StatusOr<std::vector<std::optional<double>>> d = DoubleColumn(table, "d");
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_THAT(*d, ElementsAre(std::optional<double>(2.5), std::nullopt));
  absl::StatusOr<std::vector<std::optional<double>>> f = DoubleColumn(table, "f");
  ASSERT_TRUE(f.ok()) << f.status();
  EXPECT_THAT(*f, ElementsAre(std::optional<double>(0.25), std::nullopt));
  absl::StatusOr<std::vector<std::optional<int64_t>>> i64 = Int64Column(table, "i64");
  ASSERT_TRUE(i64.ok()) << i64.status();
  EXPECT_THAT(*i64, ElementsAre(std::optional<int64_t>(-3), std::nullopt));
  absl::StatusOr<std::vector<std::optional<int64_t>>> i32 = Int64Column(table, "i32");
  ASSERT_TRUE(i32.ok()) << i32.status();
  EXPECT_THAT(*i32, ElementsAre(std::optional<int64_t>(-4), std::nullopt));
  absl::StatusOr<std::vector<std::optional<bool>>> b = BoolColumn(table, "b");
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_THAT(*b, ElementsAre(std::optional<bool>(true), std::nullopt));
}

TEST(TypedColumnTest, FailsNamingSourceAndColumn) {
  const ParquetTable table = AccessorTable();
  absl::StatusOr<std::vector<std::optional<std::string>>> missing = StringColumn(table, "nope");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(std::string(missing.status().message()), HasSubstr("hand-built: no column nope"));
  absl::StatusOr<std::vector<std::optional<double>>> wrong = DoubleColumn(table, "s");
  ASSERT_FALSE(wrong.ok());
  EXPECT_THAT(std::string(wrong.status().message()),
              HasSubstr("hand-built: column s is BYTE_ARRAY, not DOUBLE or FLOAT"));
  EXPECT_FALSE(Int64Column(table, "d").ok());
  EXPECT_FALSE(BoolColumn(table, "i64").ok());
  EXPECT_FALSE(StringColumn(table, "b").ok());
  absl::StatusOr<std::vector<std::optional<double>>> list = DoubleColumn(table, "l");
  ASSERT_FALSE(list.ok());
  EXPECT_THAT(std::string(list.status().message()), HasSubstr("column l is a LIST"));
  EXPECT_FALSE(Int64Column(table, "missing").ok());
  EXPECT_FALSE(DoubleColumn(table, "missing").ok());
}

// Null pattern B (README): map_id is null where i % 97 == 50; the other values are 74806.
TEST(TypedColumnTest, ReadsTheCorpusNullPattern) {
  const fs::path path =
      kCorpus / "a2_pw_uncompressed_dictfallback_v1_rg500_smallpages_nullsB.parquet";
  if (!fs::exists(path)) GTEST_SKIP() << path << " is absent";
  absl::StatusOr<ParquetTable> table = ReadParquetFile(path.string());
  ASSERT_TRUE(table.ok()) << table.status();
  absl::StatusOr<std::vector<std::optional<int64_t>>> map_id = Int64Column(*table, "map_id");
  ASSERT_TRUE(map_id.ok()) << map_id.status();
  ASSERT_EQ(map_id->size(), 2434u);
  for (size_t i = 0; i < map_id->size(); ++i) {
    if (i % 97 == 50) {
      EXPECT_FALSE((*map_id)[i].has_value()) << i;
    } else {
      EXPECT_EQ((*map_id)[i], 74806) << i;
    }
  }
  absl::StatusOr<std::vector<std::optional<double>>> heading = DoubleColumn(*table, "heading");
  ASSERT_TRUE(heading.ok()) << heading.status();
  for (size_t i = 1000; i < 1500; ++i) EXPECT_FALSE((*heading)[i].has_value()) << i;
  EXPECT_TRUE((*heading)[999].has_value());
  EXPECT_TRUE((*heading)[1500].has_value());
}

}  // namespace
}  // namespace trajbench::argoverse2
