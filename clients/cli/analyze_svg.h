// A minimal SVG line plot for `trajbench analyze --svg`: one or more named series of (x, y)
// points on shared linear axes, with the axis ranges printed at the corners.
#ifndef TRAJBENCH_CLIENTS_CLI_ANALYZE_SVG_H_
#define TRAJBENCH_CLIENTS_CLI_ANALYZE_SVG_H_

#include <string>
#include <utility>
#include <vector>

namespace trajbench::cli {

struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;
};

// A self-contained SVG document (640 x 400). Series without points are listed but not drawn.
std::string LinePlotSvg(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<PlotSeries>& series);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_ANALYZE_SVG_H_
