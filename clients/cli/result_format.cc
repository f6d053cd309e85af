#include "clients/cli/result_format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "absl/time/time.h"

namespace trajbench::cli {

std::string FormatValue(double value) {
  return std::isfinite(value) ? absl::StrFormat("%.4f", value) : "-";
}

std::string FormatDelta(double value) {
  return std::isfinite(value) ? absl::StrFormat("%+.4f", value) : "-";
}

std::string FormatPercent(double value) {
  return std::isfinite(value) ? absl::StrFormat("%+.1f%%", value) : "-";
}

std::string FormatInterval(const v1::MetricValue& value) {
  if (!value.has_interval()) return "";
  return absl::StrFormat("[%.4f, %.4f]", value.ci_low(), value.ci_high());
}

std::string FormatUnixMillis(int64_t unix_ms) {
  if (unix_ms == 0) return "-";
  return absl::FormatTime("%Y-%m-%dT%H:%M:%SZ", absl::FromUnixMillis(unix_ms), absl::UTCTimeZone());
}

TextTable::TextTable(std::vector<std::string> header)
    : header_(std::move(header)), right_(header_.size(), false) {}

void TextTable::AlignRight(size_t column) {
  if (column < right_.size()) right_[column] = true;
}

void TextTable::AddRow(std::vector<std::string> row) {
  row.resize(header_.size());
  rows_.push_back(std::move(row));
}

std::string TextTable::Render() const {
  std::vector<size_t> widths(header_.size());
  for (size_t column = 0; column < header_.size(); ++column) {
    widths[column] = header_[column].size();
    for (const std::vector<std::string>& row : rows_) {
      widths[column] = std::max(widths[column], row[column].size());
    }
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (size_t column = 0; column < cells.size(); ++column) {
      const std::string padding(widths[column] - cells[column].size(), ' ');
      if (column > 0) text += "  ";
      if (right_[column]) {
        absl::StrAppend(&text, padding, cells[column]);
      } else if (column + 1 < cells.size()) {
        absl::StrAppend(&text, cells[column], padding);
      } else {
        text += cells[column];
      }
    }
    return absl::StrCat(text, "\n");
  };
  std::string text = line(header_);
  std::vector<std::string> rule;
  for (size_t width : widths) rule.push_back(std::string(width, '-'));
  text += line(rule);
  for (const std::vector<std::string>& row : rows_) text += line(row);
  return text;
}

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string text = "|";
    for (const std::string& cell : cells) {
      absl::StrAppend(&text, " ", absl::StrReplaceAll(cell, {{"|", "\\|"}}), " |");
    }
    return absl::StrCat(text, "\n");
  };
  std::string text = line(header);
  text += "|";
  for (size_t column = 0; column < header.size(); ++column) text += " --- |";
  text += "\n";
  for (const std::vector<std::string>& row : rows) text += line(row);
  return text;
}

}  // namespace trajbench::cli
