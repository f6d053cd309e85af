// A uniform grid over axis-aligned item boxes in the plane, for exact nearest-item queries: the
// caller visits items cell ring by cell ring around the query point and stops as soon as its best
// distance is below the distance from the point to every cell not yet visited (an item is listed
// in every cell its box overlaps, so an unvisited item lies wholly outside the visited square).
// Only valid for distances that are at least the planar distance to the item's box.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SEGMENT_GRID_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SEGMENT_GRID_H_

#include <algorithm>
#include <cmath>
#include <vector>

namespace trajbench::metrics {

struct ItemBox {
  double min_x, min_y, max_x, max_y;
};

class SegmentGrid {
 public:
  SegmentGrid() = default;
  // `cell_size` > 0 metres; the grid is capped at max_cells_per_axis cells per axis (cells grow).
  SegmentGrid(const std::vector<ItemBox>& boxes, double cell_size, int max_cells_per_axis = 256);

  int num_items() const { return num_items_; }

  // Calls visit(item) for the items near (x, y), ring by ring, until best() is below the distance
  // to all unvisited cells (minus `slack`), or `max_rings` rings have been visited without
  // reaching that; then every remaining item is visited in index order. Items listed in several
  // visited cells are visited more than once. Non-finite points visit every item once.
  template <typename Visit, typename Best>
  void VisitNear(double x, double y, double slack, int max_rings, Visit&& visit, Best&& best) const;

 private:
  void VisitAll(auto&& visit) const {
    for (int i = 0; i < num_items_; ++i) visit(i);
  }
  void VisitCell(int cx, int cy, auto&& visit) const {
    const int cell = cy * nx_ + cx;
    for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) visit(cell_items_[k]);
  }

  int num_items_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0, cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_;  // nx_ * ny_ + 1 offsets into cell_items_
  std::vector<int> cell_items_;
};

template <typename Visit, typename Best>
void SegmentGrid::VisitNear(double x, double y, double slack, int max_rings, Visit&& visit,
                            Best&& best) const {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    VisitAll(visit);
    return;
  }
  const int cx = static_cast<int>(
      std::clamp(std::floor((x - origin_x_) / cell_), 0.0, static_cast<double>(nx_ - 1)));
  const int cy = static_cast<int>(
      std::clamp(std::floor((y - origin_y_) / cell_), 0.0, static_cast<double>(ny_ - 1)));
  for (int ring = 0; ring <= max_rings; ++ring) {
    const int x0 = cx - ring, x1 = cx + ring, y0 = cy - ring, y1 = cy + ring;
    for (int gy = std::max(y0, 0); gy <= std::min(y1, ny_ - 1); ++gy) {
      const bool edge_row = gy == y0 || gy == y1;
      for (int gx = std::max(x0, 0); gx <= std::min(x1, nx_ - 1); ++gx) {
        if (edge_row || gx == x0 || gx == x1) VisitCell(gx, gy, visit);
      }
    }
    const bool covers_left = x0 <= 0, covers_right = x1 >= nx_ - 1;
    const bool covers_bottom = y0 <= 0, covers_top = y1 >= ny_ - 1;
    if (covers_left && covers_right && covers_bottom && covers_top) return;
    // Distance from the point to the part of the grid outside the visited square.
    double bound = INFINITY;
    if (!covers_left) bound = std::min(bound, std::max(0.0, x - (origin_x_ + x0 * cell_)));
    if (!covers_right) bound = std::min(bound, std::max(0.0, origin_x_ + (x1 + 1) * cell_ - x));
    if (!covers_bottom) bound = std::min(bound, std::max(0.0, y - (origin_y_ + y0 * cell_)));
    if (!covers_top) bound = std::min(bound, std::max(0.0, origin_y_ + (y1 + 1) * cell_ - y));
    if (static_cast<double>(best()) < bound - slack) return;
  }
  VisitAll(visit);
}

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_SEGMENT_GRID_H_
