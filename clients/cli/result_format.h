// Number, time and table formatting shared by the renderers of server replies (leaderboard,
// submissions): metric values with four decimals ("-" for NaN), signed deltas, percentages,
// 95 % intervals "[lo, hi]", UTC times, and a fixed-width text table whose numeric columns are
// right-aligned.
#ifndef TRAJBENCH_CLIENTS_CLI_RESULT_FORMAT_H_
#define TRAJBENCH_CLIENTS_CLI_RESULT_FORMAT_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "trajbench/v1/results.pb.h"

namespace trajbench::cli {

// "1.2346"; "-" when not finite.
std::string FormatValue(double value);
// "+0.5000" / "-0.5000"; "-" when not finite.
std::string FormatDelta(double value);
// "+12.5%"; "-" when not finite (the server sends NaN when the ID value is 0).
std::string FormatPercent(double value);
// "[1.1000, 1.3000]" when the value has an interval, else "".
std::string FormatInterval(const v1::MetricValue& value);
// "2026-12-13T22:00:00Z"; "-" for 0 (not happened yet).
std::string FormatUnixMillis(int64_t unix_ms);

// A fixed-width table: columns separated by two spaces, a dashed rule under the header, the
// columns listed in `right_aligned` (by index) right-aligned, every line ending in a newline.
class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header);
  void AlignRight(size_t column);
  // Rows shorter than the header are padded with empty cells.
  void AddRow(std::vector<std::string> row);
  std::string Render() const;

 private:
  std::vector<std::string> header_;
  std::vector<bool> right_;
  std::vector<std::vector<std::string>> rows_;
};

// A Markdown table: "| a | b |", a separator row, then the rows ("|" in cells escaped).
std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_RESULT_FORMAT_H_
