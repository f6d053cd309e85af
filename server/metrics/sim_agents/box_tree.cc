#include "server/metrics/sim_agents/box_tree.h"

#include <numeric>

namespace trajbench::metrics {
namespace {

constexpr int kLeafItems = 4;

ItemBox Union(const ItemBox& a, const ItemBox& b) {
  return ItemBox{std::min(a.min_x, b.min_x), std::min(a.min_y, b.min_y), std::max(a.max_x, b.max_x),
                 std::max(a.max_y, b.max_y)};
}

}  // namespace

BoxTree::BoxTree(const std::vector<ItemBox>& boxes) {
  if (boxes.empty()) return;
  order_.resize(boxes.size());
  std::iota(order_.begin(), order_.end(), 0);
  nodes_.reserve(2 * boxes.size() / kLeafItems + 2);
  nodes_.emplace_back();
  Build(boxes, 0, 0, static_cast<int>(boxes.size()));
}

// Fills nodes_[index] with order_[first, first + count). Median split along the longer axis of
// the box centres, so the depth is at most log2(count / kLeafItems) + 2; the two children of an
// inner node are adjacent.
void BoxTree::Build(const std::vector<ItemBox>& boxes, int index, int first, int count) {
  ItemBox bounds = boxes[order_[first]];
  float lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  for (int k = first; k < first + count; ++k) {
    const ItemBox& box = boxes[order_[k]];
    bounds = Union(bounds, box);
    const float cx = box.min_x + box.max_x, cy = box.min_y + box.max_y;
    lo_x = std::min(lo_x, cx);
    hi_x = std::max(hi_x, cx);
    lo_y = std::min(lo_y, cy);
    hi_y = std::max(hi_y, cy);
  }
  nodes_[index].box = bounds;
  if (count <= kLeafItems) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return;
  }
  const bool split_x = hi_x - lo_x >= hi_y - lo_y;
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](int a, int b) {
                     const ItemBox& p = boxes[a];
                     const ItemBox& q = boxes[b];
                     return split_x ? p.min_x + p.max_x < q.min_x + q.max_x
                                    : p.min_y + p.max_y < q.min_y + q.max_y;
                   });
  const int children = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[index].first = children;
  nodes_[index].count = 0;
  Build(boxes, children, first, half);
  Build(boxes, children + 1, first + half, count - half);
}

}  // namespace trajbench::metrics
