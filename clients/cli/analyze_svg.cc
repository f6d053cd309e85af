#include "clients/cli/analyze_svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace trajbench::cli {

std::string LinePlotSvg(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<PlotSeries>& series) {
  constexpr double kWidth = 640;
  constexpr double kHeight = 400;
  constexpr double kLeft = 70;
  constexpr double kRight = 20;
  constexpr double kTop = 40;
  constexpr double kBottom = 50;
  constexpr std::array<const char*, 4> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  double x_min = std::numeric_limits<double>::infinity();
  double x_max = -x_min;
  double y_min = x_min;
  double y_max = -x_min;
  for (const PlotSeries& s : series) {
    for (const auto& [x, y] : s.points) {
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  }
  if (!std::isfinite(x_min)) {
    x_min = y_min = 0;
    x_max = y_max = 1;
  }
  if (x_max == x_min) x_max = x_min + 1;
  if (y_max == y_min) y_max = y_min + 1;
  auto px = [&](double x) {
    return kLeft + (x - x_min) / (x_max - x_min) * (kWidth - kLeft - kRight);
  };
  auto py = [&](double y) {
    return kHeight - kBottom - (y - y_min) / (y_max - y_min) * (kHeight - kTop - kBottom);
  };
  std::string svg = absl::StrFormat(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%%\" height=\"100%%\" "
      "fill=\"white\"/>\n<text x=\"%f\" y=\"20\" text-anchor=\"middle\" "
      "font-size=\"14\">%s</text>\n",
      static_cast<int>(kWidth), static_cast<int>(kHeight), kWidth / 2, title);
  absl::StrAppendFormat(&svg,
                        "<rect x=\"%f\" y=\"%f\" width=\"%f\" height=\"%f\" fill=\"none\" "
                        "stroke=\"black\"/>\n",
                        kLeft, kTop, kWidth - kLeft - kRight, kHeight - kTop - kBottom);
  absl::StrAppendFormat(&svg,
                        "<text x=\"%f\" y=\"%f\" text-anchor=\"middle\">%s</text>\n"
                        "<text x=\"15\" y=\"%f\" transform=\"rotate(-90 15 %f)\" "
                        "text-anchor=\"middle\">%s</text>\n",
                        kWidth / 2, kHeight - 10, x_label, kHeight / 2, kHeight / 2, y_label);
  absl::StrAppendFormat(&svg,
                        "<text x=\"%f\" y=\"%f\">%.4g</text><text x=\"%f\" y=\"%f\" "
                        "text-anchor=\"end\">%.4g</text>\n<text x=\"%f\" y=\"%f\" "
                        "text-anchor=\"end\">%.4g</text><text x=\"%f\" y=\"%f\" "
                        "text-anchor=\"end\">%.4g</text>\n",
                        kLeft, kHeight - kBottom + 15, x_min, kWidth - kRight,
                        kHeight - kBottom + 15, x_max, kLeft - 4, kHeight - kBottom, y_min,
                        kLeft - 4, kTop + 10, y_max);
  for (std::size_t i = 0; i < series.size(); ++i) {
    const char* colour = kColours[i % kColours.size()];
    std::string points;
    for (const auto& [x, y] : series[i].points) {
      absl::StrAppendFormat(&points, "%.2f,%.2f ", px(x), py(y));
    }
    if (!points.empty()) {
      absl::StrAppendFormat(&svg,
                            "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\" "
                            "points=\"%s\"/>\n",
                            colour, points);
    }
    absl::StrAppendFormat(&svg, "<text x=\"%f\" y=\"%f\" fill=\"%s\">%s</text>\n", kLeft + 10,
                          kTop + 18 + 16 * static_cast<double>(i), colour, series[i].name);
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace trajbench::cli
