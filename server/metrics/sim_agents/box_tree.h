// A bounding-volume hierarchy over axis-aligned item boxes in the plane, for exact nearest-item
// queries by branch and bound: the caller's visit(item) is offered the items whose box may still
// hold something nearer than its current best, nearest subtree first. Valid for any distance that
// is at least the planar distance from the point to the item's box (e.g. the distance to a
// segment, or the Sim Agents road-edge distance with z stretched).
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_TREE_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_TREE_H_

#include <algorithm>
#include <cmath>
#include <vector>

namespace trajbench::metrics {

struct ItemBox {
  float min_x, min_y, max_x, max_y;
};

class BoxTree {
 public:
  BoxTree() = default;
  explicit BoxTree(const std::vector<ItemBox>& boxes);

  // Calls visit(item) for every item whose box is within best() + slack of (x, y) at the moment
  // its subtree is reached (best() may shrink as items are visited). Items are visited at most
  // once. Non-finite points visit every item.
  template <typename Visit, typename Best>
  void VisitNear(float x, float y, float slack, Visit&& visit, Best&& best) const;

 private:
  struct Node {
    ItemBox box;
    int first = 0;  // leaf: items order_[first, first + count); inner: children first, first + 1
    int count = 0;  // 0 for an inner node
  };
  static float Distance(const ItemBox& box, float x, float y) {
    const float dx = std::max({box.min_x - x, 0.0f, x - box.max_x});
    const float dy = std::max({box.min_y - y, 0.0f, y - box.max_y});
    return std::sqrt(dx * dx + dy * dy);
  }
  void Build(const std::vector<ItemBox>& boxes, int index, int first, int count);

  std::vector<Node> nodes_;  // nodes_[0] is the root when there is an item
  std::vector<int> order_;   // item indices, grouped by leaf
};

template <typename Visit, typename Best>
void BoxTree::VisitNear(float x, float y, float slack, Visit&& visit, Best&& best) const {
  if (nodes_.empty()) return;
  if (!std::isfinite(x) || !std::isfinite(y)) {
    for (int item : order_) visit(item);
    return;
  }
  // Depth is about log2(items / leaf size); 64 entries hold any tree this class builds.
  int stack[64];
  float stack_distance[64];
  int size = 0;
  stack[size] = 0;
  stack_distance[size++] = Distance(nodes_[0].box, x, y);
  while (size > 0) {
    --size;
    const int index = stack[size];
    if (stack_distance[size] - slack > best()) continue;
    const Node& node = nodes_[index];
    if (node.count > 0) {
      for (int k = node.first; k < node.first + node.count; ++k) visit(order_[k]);
      continue;
    }
    const int a = node.first, b = node.first + 1;
    const float da = Distance(nodes_[a].box, x, y), db = Distance(nodes_[b].box, x, y);
    // The nearer child goes on top of the stack.
    if (da <= db) {
      stack[size] = b;
      stack_distance[size++] = db;
      stack[size] = a;
      stack_distance[size++] = da;
    } else {
      stack[size] = a;
      stack_distance[size++] = da;
      stack[size] = b;
      stack_distance[size++] = db;
    }
  }
}

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_TREE_H_
