#include "server/metrics/sim_agents/segment_grid.h"

namespace trajbench::metrics {

SegmentGrid::SegmentGrid(const std::vector<ItemBox>& boxes, double cell_size,
                         int max_cells_per_axis)
    : num_items_(static_cast<int>(boxes.size())) {
  if (boxes.empty()) {
    cell_start_.assign(2, 0);
    return;
  }
  double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
  for (const ItemBox& box : boxes) {
    min_x = std::min(min_x, box.min_x);
    min_y = std::min(min_y, box.min_y);
    max_x = std::max(max_x, box.max_x);
    max_y = std::max(max_y, box.max_y);
  }
  const double extent = std::max(max_x - min_x, max_y - min_y);
  cell_ = std::max(cell_size, extent / max_cells_per_axis);
  if (!(cell_ > 0.0)) cell_ = 1.0;
  origin_x_ = min_x;
  origin_y_ = min_y;
  nx_ =
      std::clamp(static_cast<int>(std::floor((max_x - min_x) / cell_)) + 1, 1, max_cells_per_axis);
  ny_ =
      std::clamp(static_cast<int>(std::floor((max_y - min_y) / cell_)) + 1, 1, max_cells_per_axis);
  auto cell_x = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - origin_x_) / cell_)), 0, nx_ - 1);
  };
  auto cell_y = [&](double v) {
    return std::clamp(static_cast<int>(std::floor((v - origin_y_) / cell_)), 0, ny_ - 1);
  };
  std::vector<int> counts(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (const ItemBox& box : boxes) {
    for (int gy = cell_y(box.min_y); gy <= cell_y(box.max_y); ++gy) {
      for (int gx = cell_x(box.min_x); gx <= cell_x(box.max_x); ++gx) ++counts[gy * nx_ + gx + 1];
    }
  }
  for (size_t i = 1; i < counts.size(); ++i) counts[i] += counts[i - 1];
  cell_start_ = counts;
  cell_items_.resize(counts.back());
  for (int item = 0; item < num_items_; ++item) {
    const ItemBox& box = boxes[item];
    for (int gy = cell_y(box.min_y); gy <= cell_y(box.max_y); ++gy) {
      for (int gx = cell_x(box.min_x); gx <= cell_x(box.max_x); ++gx) {
        cell_items_[counts[gy * nx_ + gx]++] = item;
      }
    }
  }
}

}  // namespace trajbench::metrics
