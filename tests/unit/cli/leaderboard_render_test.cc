#include "clients/cli/leaderboard_render.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/str_split.h"

namespace trajbench::cli {
namespace {

v1::MetricValue Value(double value, double low, double high) {
  v1::MetricValue metric;
  metric.set_value(value);
  metric.set_has_interval(true);
  metric.set_ci_low(low);
  metric.set_ci_high(high);
  return metric;
}

// Two rows of a suite with one metric column, minFDE6. Row 1: ID 1.0 [0.9, 1.1], OoD 1.5
// [1.2, 1.8], so Delta = 1.5 - 1.0 = 0.5 and Delta % = 100 * 0.5 / 1.0 = 50. Row 2: ID 0 (the
// server sends Delta % NaN), OoD 2.0, Delta 2.0, no intervals.
v1::Leaderboard TwoRowBoard() {
  v1::Leaderboard board;
  board.set_suite("a2-to-wo-marginal");
  board.set_metric("ood.minFDE6");
  board.set_order("asc");
  board.set_total(7);
  board.set_ood_split("wo-val");
  v1::LeaderboardRow* first = board.add_rows();
  first->set_rank(1);
  first->set_submission_id(12);
  first->set_name("lane_follow");
  first->set_version("1.0");
  first->set_user("alice");
  first->set_trained_on("a2-train");
  first->set_kind(v1::SUBMISSION_KIND_PLUGIN);
  first->set_parameter_count(42);
  first->set_predict_ms_p50(0.1);
  first->set_predict_ms_p95(0.25);
  first->set_finished_unix_ms(1000);
  first->set_ranked_value(1.5);
  v1::LeaderboardCell* cell = first->add_cells();
  cell->set_metric("minFDE6");
  *cell->mutable_id() = Value(1.0, 0.9, 1.1);
  *cell->mutable_ood() = Value(1.5, 1.2, 1.8);
  cell->set_delta(0.5);
  cell->set_delta_percent(50.0);
  v1::LeaderboardRow* second = board.add_rows();
  second->set_rank(2);
  second->set_submission_id(3);
  second->set_name("remote_cv");
  second->set_user("bob");
  second->set_kind(v1::SUBMISSION_KIND_REMOTE);
  second->set_ranked_value(2.0);
  cell = second->add_cells();
  cell->set_metric("minFDE6");
  cell->mutable_id()->set_value(0.0);
  cell->mutable_ood()->set_value(2.0);
  cell->set_delta(2.0);
  cell->set_delta_percent(std::numeric_limits<double>::quiet_NaN());
  return board;
}

// A table line's cells: the columns are separated by at least two spaces, and no cell of the
// board above holds two spaces in a row.
std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  for (absl::string_view cell : absl::StrSplit(line, "  ", absl::SkipWhitespace())) {
    cells.push_back(std::string(absl::StripAsciiWhitespace(cell)));
  }
  return cells;
}

TEST(LeaderboardToTableTest, ColumnsInOrder) {
  const std::vector<std::string> lines =
      absl::StrSplit(LeaderboardToTable(TwoRowBoard()), '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 5u);  // caption, header, rule, two rows
  EXPECT_EQ(lines[0],
            "suite a2-to-wo-marginal, ranked by ood.minFDE6 asc, 2 of 7 finished "
            "submissions");
  EXPECT_EQ(
      Cells(lines[1]),
      (std::vector<std::string>{"rank", "model", "user", "trained on", "minFDE6 ID", "minFDE6 OoD",
                                "minFDE6 Delta", "minFDE6 Delta %", "params", "ms p50", "ms p95"}));
  EXPECT_EQ(Cells(lines[3]),
            (std::vector<std::string>{"1", "lane_follow 1.0", "alice", "a2-train", "1.0000",
                                      "1.5000", "+0.5000", "+50.0%", "42", "0.100", "0.250"}));
  // The second row has no version and no training set: its cells are empty, not shifted, so
  // the numbers still sit under their headers (the rank and the ms p95 column end where their
  // headers end), and Delta % of an ID value 0 shows "-".
  const std::string& header = lines[1];
  const std::string& second = lines[4];
  ASSERT_EQ(second.size(), header.size());
  EXPECT_EQ(second.substr(header.find("rank"), 4), "   2");
  EXPECT_EQ(second.substr(header.size() - 5), "0.000");
  EXPECT_EQ(Cells(second), (std::vector<std::string>{"2", "remote_cv", "bob", "0.0000", "2.0000",
                                                     "+2.0000", "-", "0", "0.000", "0.000"}));
}

TEST(LeaderboardToMarkdownTest, IntervalsNextToIdAndOod) {
  const std::vector<std::string> lines =
      absl::StrSplit(LeaderboardToMarkdown(TwoRowBoard()), '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 5u);  // caption, header, separator, two rows
  EXPECT_EQ(lines[1],
            "| rank | model | user | trained on | minFDE6 ID | minFDE6 OoD | minFDE6 Delta | "
            "minFDE6 Delta % | params | ms p50 | ms p95 |");
  EXPECT_EQ(lines[3],
            "| 1 | lane_follow 1.0 | alice | a2-train | 1.0000 [0.9000, 1.1000] | "
            "1.5000 [1.2000, 1.8000] | +0.5000 | +50.0% | 42 | 0.100 | 0.250 |");
  EXPECT_EQ(lines[4],
            "| 2 | remote_cv | bob |  | 0.0000 | 2.0000 | +2.0000 | - | 0 | 0.000 | 0.000 |");
}

TEST(LeaderboardToJsonTest, DocumentedKeysAndNullForNonFinite) {
  const nlohmann::ordered_json json = LeaderboardToJson(TwoRowBoard());
  EXPECT_EQ(json["suite"], "a2-to-wo-marginal");
  EXPECT_EQ(json["metric"], "ood.minFDE6");
  EXPECT_EQ(json["order"], "asc");
  EXPECT_EQ(json["total"], 7);
  EXPECT_EQ(json["ood_split"], "wo-val");
  ASSERT_EQ(json["rows"].size(), 2u);
  const nlohmann::ordered_json& first = json["rows"][0];
  EXPECT_EQ(first["rank"], 1);
  EXPECT_EQ(first["submission_id"], 12);
  EXPECT_EQ(first["name"], "lane_follow");
  EXPECT_EQ(first["version"], "1.0");
  EXPECT_EQ(first["kind"], "plugin");
  EXPECT_EQ(first["parameter_count"], 42);
  EXPECT_DOUBLE_EQ(first["predict_ms_p95"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(first["ranked_value"].get<double>(), 1.5);
  const nlohmann::ordered_json& cell = first["metrics"]["minFDE6"];
  EXPECT_DOUBLE_EQ(cell["id"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(cell["ood"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(cell["delta"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(cell["delta_percent"].get<double>(), 50.0);
  EXPECT_DOUBLE_EQ(cell["id_ci95"][0].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(cell["ood_ci95"][1].get<double>(), 1.8);
  const nlohmann::ordered_json& second = json["rows"][1]["metrics"]["minFDE6"];
  EXPECT_EQ(json["rows"][1]["kind"], "remote");
  EXPECT_TRUE(second["delta_percent"].is_null());
  EXPECT_TRUE(second["id_ci95"].is_null());
}

// An ID-only suite (no ood_split): one column per metric, the ID value; no OoD, no deltas.
TEST(LeaderboardToTableTest, IdOnlySuiteShowsTheIdColumnAlone) {
  v1::Leaderboard board = TwoRowBoard();
  board.set_metric("id.minFDE6");
  board.clear_ood_split();
  const std::vector<std::string> lines =
      absl::StrSplit(LeaderboardToTable(board), '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(Cells(lines[1]),
            (std::vector<std::string>{"rank", "model", "user", "trained on", "minFDE6 ID", "params",
                                      "ms p50", "ms p95"}));
  EXPECT_EQ(Cells(lines[3]), (std::vector<std::string>{"1", "lane_follow 1.0", "alice", "a2-train",
                                                       "1.0000", "42", "0.100", "0.250"}));
  const std::vector<std::string> markdown =
      absl::StrSplit(LeaderboardToMarkdown(board), '\n', absl::SkipEmpty());
  EXPECT_EQ(markdown[1],
            "| rank | model | user | trained on | minFDE6 ID | params | ms p50 | ms p95 |");
  EXPECT_EQ(LeaderboardToJson(board)["ood_split"], "");
}

TEST(LeaderboardToTableTest, EmptyBoardHasHeaderOnly) {
  v1::Leaderboard board;
  board.set_suite("s");
  board.set_metric("ood.m");
  board.set_order("desc");
  const std::vector<std::string> lines =
      absl::StrSplit(LeaderboardToTable(board), '\n', absl::SkipEmpty());
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "suite s, ranked by ood.m desc, 0 of 0 finished submissions");
  EXPECT_EQ(Cells(lines[1]), (std::vector<std::string>{"rank", "model", "user", "trained on",
                                                       "params", "ms p50", "ms p95"}));
}

}  // namespace
}  // namespace trajbench::cli
