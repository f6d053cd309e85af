#include "clients/cli/leaderboard_render.h"

#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "clients/cli/result_format.h"

namespace trajbench::cli {
namespace {

// The metric names of the board's columns: the cells of its first row (every row has one cell
// per suite metric, in the same order).
std::vector<std::string> MetricColumns(const v1::Leaderboard& board) {
  std::vector<std::string> metrics;
  if (board.rows_size() == 0) return metrics;
  for (const v1::LeaderboardCell& cell : board.rows(0).cells()) metrics.push_back(cell.metric());
  return metrics;
}

// The cell of `row` for `metric`, or nullptr when the row has none.
const v1::LeaderboardCell* FindCell(const v1::LeaderboardRow& row, const std::string& metric) {
  for (const v1::LeaderboardCell& cell : row.cells()) {
    if (cell.metric() == metric) return &cell;
  }
  return nullptr;
}

std::string ModelName(const v1::LeaderboardRow& row) {
  return row.version().empty() ? row.name() : absl::StrCat(row.name(), " ", row.version());
}

// The per-metric columns: ID, OoD, Delta and Delta %, or ID alone for an ID-only suite.
std::vector<const char*> MetricColumnSuffixes(const v1::Leaderboard& board) {
  if (board.ood_split().empty()) return {" ID"};
  return {" ID", " OoD", " Delta", " Delta %"};
}

std::vector<std::string> Header(const v1::Leaderboard& board,
                                const std::vector<std::string>& metrics) {
  std::vector<std::string> header = {"rank", "model", "user", "trained on"};
  for (const std::string& metric : metrics) {
    for (const char* column : MetricColumnSuffixes(board)) {
      header.push_back(absl::StrCat(metric, column));
    }
  }
  for (const char* column : {"params", "ms p50", "ms p95"}) header.push_back(column);
  return header;
}

// One row's cells; `with_intervals` appends the ID and OoD intervals (Markdown).
std::vector<std::string> RowCells(const v1::Leaderboard& board, const v1::LeaderboardRow& row,
                                  const std::vector<std::string>& metrics, bool with_intervals) {
  const size_t per_metric = MetricColumnSuffixes(board).size();
  std::vector<std::string> cells = {absl::StrCat(row.rank()), ModelName(row), row.user(),
                                    row.trained_on()};
  auto with_interval = [with_intervals](const v1::MetricValue& value) {
    const std::string interval = FormatInterval(value);
    if (!with_intervals || interval.empty()) return FormatValue(value.value());
    return absl::StrCat(FormatValue(value.value()), " ", interval);
  };
  for (const std::string& metric : metrics) {
    const v1::LeaderboardCell* cell = FindCell(row, metric);
    if (cell == nullptr) {
      cells.insert(cells.end(), per_metric, "-");
      continue;
    }
    cells.push_back(with_interval(cell->id()));
    if (per_metric == 1) continue;
    cells.push_back(with_interval(cell->ood()));
    cells.push_back(FormatDelta(cell->delta()));
    cells.push_back(FormatPercent(cell->delta_percent()));
  }
  cells.push_back(absl::StrCat(row.parameter_count()));
  cells.push_back(absl::StrFormat("%.3f", row.predict_ms_p50()));
  cells.push_back(absl::StrFormat("%.3f", row.predict_ms_p95()));
  return cells;
}

// The line above a table: "suite a2-to-wo-marginal, ranked by ood.minFDE6 asc, 3 of 3".
std::string Caption(const v1::Leaderboard& board) {
  return absl::StrCat("suite ", board.suite(), ", ranked by ", board.metric(), " ", board.order(),
                      ", ", board.rows_size(), " of ", board.total(), " finished submissions\n");
}

nlohmann::ordered_json IntervalJson(const v1::MetricValue& value) {
  if (!value.has_interval()) return nullptr;
  return nlohmann::ordered_json::array({JsonNumber(value.ci_low()), JsonNumber(value.ci_high())});
}

}  // namespace

std::string SubmissionKindName(v1::SubmissionKind kind) {
  switch (kind) {
    case v1::SUBMISSION_KIND_PLUGIN:
      return "plugin";
    case v1::SUBMISSION_KIND_REMOTE:
      return "remote";
    default:
      return "unspecified";
  }
}

nlohmann::ordered_json JsonNumber(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

std::string LeaderboardToTable(const v1::Leaderboard& board) {
  const std::vector<std::string> metrics = MetricColumns(board);
  TextTable table(Header(board, metrics));
  table.AlignRight(0);
  const size_t columns = 4 + MetricColumnSuffixes(board).size() * metrics.size() + 3;
  for (size_t column = 4; column < columns; ++column) table.AlignRight(column);
  for (const v1::LeaderboardRow& row : board.rows()) {
    table.AddRow(RowCells(board, row, metrics, false));
  }
  return absl::StrCat(Caption(board), table.Render());
}

std::string LeaderboardToMarkdown(const v1::Leaderboard& board) {
  const std::vector<std::string> metrics = MetricColumns(board);
  std::vector<std::vector<std::string>> rows;
  for (const v1::LeaderboardRow& row : board.rows()) {
    rows.push_back(RowCells(board, row, metrics, true));
  }
  return absl::StrCat("**", board.suite(), "**, ranked by `", board.metric(), "` (", board.order(),
                      "), ", board.rows_size(), " of ", board.total(), " finished submissions\n\n",
                      MarkdownTable(Header(board, metrics), rows));
}

nlohmann::ordered_json LeaderboardToJson(const v1::Leaderboard& board) {
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const v1::LeaderboardRow& row : board.rows()) {
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (const v1::LeaderboardCell& cell : row.cells()) {
      metrics[cell.metric()] = {{"id", JsonNumber(cell.id().value())},
                                {"id_ci95", IntervalJson(cell.id())},
                                {"ood", JsonNumber(cell.ood().value())},
                                {"ood_ci95", IntervalJson(cell.ood())},
                                {"delta", JsonNumber(cell.delta())},
                                {"delta_percent", JsonNumber(cell.delta_percent())}};
    }
    rows.push_back({{"rank", row.rank()},
                    {"submission_id", row.submission_id()},
                    {"name", row.name()},
                    {"version", row.version()},
                    {"user", row.user()},
                    {"trained_on", row.trained_on()},
                    {"kind", SubmissionKindName(row.kind())},
                    {"parameter_count", row.parameter_count()},
                    {"predict_ms_p50", JsonNumber(row.predict_ms_p50())},
                    {"predict_ms_p95", JsonNumber(row.predict_ms_p95())},
                    {"finished_unix_ms", row.finished_unix_ms()},
                    {"ranked_value", JsonNumber(row.ranked_value())},
                    {"metrics", std::move(metrics)}});
  }
  return {{"suite", board.suite()}, {"metric", board.metric()},       {"order", board.order()},
          {"total", board.total()}, {"ood_split", board.ood_split()}, {"rows", std::move(rows)}};
}

}  // namespace trajbench::cli
