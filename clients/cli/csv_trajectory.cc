#include "clients/cli/csv_trajectory.h"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::cli {
namespace {

// Debian's Abseil has its own string_view type, so the splitting here is plain std::string_view.
std::string_view Trim(std::string_view text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const size_t end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

bool ParseNumber(std::string_view field, double& value) {
  field = Trim(field);
  if (field.empty()) return false;
  if (field.front() == '+') field.remove_prefix(1);
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

}  // namespace

absl::StatusOr<CsvTrajectory> ParseCsvTrajectory(std::string_view text, std::string_view source) {
  std::vector<std::array<double, 5>> rows;
  size_t columns = 0;
  int line_number = 0;
  bool seen_content = false;
  for (std::string_view line : Split(text, '\n')) {
    ++line_number;
    line = Trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = Split(line, ',');
    const auto where = [&] { return absl::StrCat(std::string(source), ":", line_number, ": "); };
    double first = 0.0;
    if (!seen_content && !ParseNumber(fields[0], first)) {
      seen_content = true;  // header line
      continue;
    }
    seen_content = true;
    if (fields.size() != 3 && fields.size() != 5) {
      return absl::InvalidArgumentError(absl::StrCat(
          where(), "expected 3 (t,x,y) or 5 (t,x,y,vx,vy) fields, got ", fields.size()));
    }
    if (columns != 0 && fields.size() != columns) {
      return absl::InvalidArgumentError(absl::StrCat(where(), "row has ", fields.size(),
                                                     " fields but earlier rows have ", columns));
    }
    columns = fields.size();
    std::array<double, 5> row{};
    for (size_t i = 0; i < fields.size(); ++i) {
      if (!ParseNumber(fields[i], row[i])) {
        return absl::InvalidArgumentError(absl::StrCat(where(), "field ", i + 1, " ('",
                                                       std::string(Trim(fields[i])),
                                                       "') is not a finite number"));
      }
    }
    if (!rows.empty() && !(row[0] > rows.back()[0])) {
      return absl::InvalidArgumentError(absl::StrCat(
          where(), "time ", row[0], " does not follow the previous time ", rows.back()[0]));
    }
    rows.push_back(row);
  }
  if (rows.size() < 2) {
    return absl::InvalidArgumentError(
        absl::StrCat(std::string(source), ": need at least 2 data rows, found ", rows.size()));
  }
  CsvTrajectory trajectory;
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  trajectory.times.resize(n);
  trajectory.positions.resize(n, 2);
  trajectory.has_velocity = columns == 5;
  if (trajectory.has_velocity) trajectory.velocities.resize(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    trajectory.times(i) = rows[i][0];
    trajectory.positions.row(i) << rows[i][1], rows[i][2];
    if (trajectory.has_velocity) trajectory.velocities.row(i) << rows[i][3], rows[i][4];
  }
  return trajectory;
}

absl::StatusOr<CsvTrajectory> ReadCsvTrajectory(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return absl::NotFoundError(absl::StrCat(path, ": cannot open file"));
  std::ostringstream content;
  content << file.rdbuf();
  if (file.bad()) return absl::DataLossError(absl::StrCat(path, ": read error"));
  return ParseCsvTrajectory(content.str(), path);
}

}  // namespace trajbench::cli
