#include "server/metrics/sim_agents/box_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace trajbench::metrics {
namespace {

// Planar distance from a point to a box, written out independently of the tree.
float BoxDistance(const ItemBox& box, float x, float y) {
  const float dx = x < box.min_x ? box.min_x - x : (x > box.max_x ? x - box.max_x : 0.0f);
  const float dy = y < box.min_y ? box.min_y - y : (y > box.max_y ? y - box.max_y : 0.0f);
  return std::sqrt(dx * dx + dy * dy);
}

TEST(BoxTreeTest, FindsTheNearestBoxOfABruteForceScan) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> position(-200.0f, 200.0f), size(0.0f, 6.0f);
  std::vector<ItemBox> boxes;
  for (int i = 0; i < 1000; ++i) {
    const float x = position(random), y = position(random);
    boxes.push_back(ItemBox{x, y, x + size(random), y + size(random)});
  }
  const BoxTree tree(boxes);
  for (int query = 0; query < 500; ++query) {
    const float x = 1.5f * position(random), y = 1.5f * position(random);
    float brute = INFINITY;
    for (const ItemBox& box : boxes) brute = std::min(brute, BoxDistance(box, x, y));
    float best = INFINITY;
    std::vector<int> visits(boxes.size(), 0);
    tree.VisitNear(
        x, y, 0.0f,
        [&](int item) {
          ++visits[item];
          best = std::min(best, BoxDistance(boxes[item], x, y));
        },
        [&] { return best; });
    EXPECT_EQ(best, brute) << "query " << x << ", " << y;
    for (int count : visits) ASSERT_LE(count, 1);
  }
}

TEST(BoxTreeTest, NonFinitePointVisitsEveryItemAndEmptyTreeNone) {
  const std::vector<ItemBox> boxes = {{0, 0, 1, 1}, {5, 5, 6, 6}, {9, 0, 10, 1}};
  const BoxTree tree(boxes);
  int visits = 0;
  tree.VisitNear(
      NAN, 0.0f, 0.0f, [&](int) { ++visits; }, [] { return 0.0f; });
  EXPECT_EQ(visits, 3);

  const BoxTree empty(std::vector<ItemBox>{});
  visits = 0;
  empty.VisitNear(
      0.0f, 0.0f, 0.0f, [&](int) { ++visits; }, [] { return INFINITY; });
  EXPECT_EQ(visits, 0);
}

}  // namespace
}  // namespace trajbench::metrics
