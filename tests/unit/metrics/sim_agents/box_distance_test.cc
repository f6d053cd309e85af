#include "server/metrics/sim_agents/box_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "server/metrics/sim_agents/nearest_object_distance.h"
#include "server/metrics/sim_agents/scene_trajectories.h"

namespace trajbench::metrics {
namespace {

constexpr float kPi = 3.14159265f;

// A scene of boxes at one step; box = x, y, length, width, heading (z and height do not matter).
struct Box {
  float x, y, length, width, heading;
};
SceneTrajectories OneStepScene(const std::vector<Box>& boxes, std::vector<uint8_t> valid) {
  SceneTrajectories scene;
  scene.num_objects = static_cast<int>(boxes.size());
  scene.num_steps = 1;
  for (const Box& box : boxes) {
    scene.x.push_back(box.x);
    scene.y.push_back(box.y);
    scene.z.push_back(0.0f);
    scene.heading.push_back(box.heading);
    scene.length.push_back(box.length);
    scene.width.push_back(box.width);
    scene.height.push_back(1.0f);
  }
  scene.valid = std::move(valid);
  return scene;
}

float NearestOfFirst(const std::vector<Box>& boxes, std::vector<uint8_t> valid, float factor) {
  const SceneTrajectories scene = OneStepScene(boxes, std::move(valid));
  return DistanceToNearestObject(scene, ComputeRoundedBoxShapes(scene, factor), 0, 0, factor);
}

// reference/waymo.md section 6 item 2, rounding 0, box 1 evaluated.
TEST(NearestObjectDistanceTest, UpstreamTouchingAndSeparatedBoxes) {
  // x in [-1, 1] and [1, 5]: touching.
  EXPECT_NEAR(NearestOfFirst({{0, 0, 2, 1, 0}, {3, 0, 4, 1, 0}}, {1, 1}, 0.0f), 0.0f, 1e-6);
  // y in [-0.5, 0.5] and [0.5, 2.5] (width 2 along y): touching.
  EXPECT_NEAR(NearestOfFirst({{0, 0, 1, 1, 0}, {0, 1.5f, 1, 2, 0}}, {1, 1}, 0.0f), 0.0f, 1e-6);
  // Rotated by pi/2 the first box spans x in [-0.5, 0.5]; the second spans [0.5, 1.5].
  EXPECT_NEAR(NearestOfFirst({{0, 0, 2, 1, kPi / 2}, {1, 0, 1, 1, 0}}, {1, 1}, 0.0f), 0.0f, 1e-6);
  // x in [5, 7] and [-7, -5]: 10 apart.
  EXPECT_NEAR(NearestOfFirst({{6, 0, 2, 1, kPi}, {-6, 0, 2, 1, 0}}, {1, 1}, 0.0f), 10.0f, 1e-5);
}

TEST(NearestObjectDistanceTest, InvalidPartnerOrSelfGivesSentinel) {
  EXPECT_EQ(NearestOfFirst({{0, 0, 2, 1, 0}, {3, 0, 4, 1, 0}}, {1, 0}, 0.0f), kSentinelDistance);
  EXPECT_EQ(NearestOfFirst({{0, 0, 2, 1, 0}, {3, 0, 4, 1, 0}}, {0, 1}, 0.0f), kSentinelDistance);
  EXPECT_EQ(NearestOfFirst({{0, 0, 2, 1, 0}}, {1}, 0.7f), kSentinelDistance);
}

// Min over partners: partners at gaps 7 and 2 (plain boxes, rounding 0).
TEST(NearestObjectDistanceTest, TakesTheClosestPartner) {
  EXPECT_NEAR(NearestOfFirst({{0, 0, 2, 2, 0}, {9, 0, 2, 2, 0}, {0, 4, 2, 2, 0}}, {1, 1, 1}, 0.0f),
              2.0f, 1e-6);
}

// Overlap: x in [-1, 1] and [0, 2] (y identical): penetration depth 1.
TEST(NearestObjectDistanceTest, OverlapIsNegativePenetration) {
  EXPECT_NEAR(NearestOfFirst({{0, 0, 2, 2, 0}, {1, 0, 2, 2, 0}}, {1, 1}, 0.0f), -1.0f, 1e-6);
}

// Upstream rounding cases: 2x2 box at (0, 0) vs 6x4 box at (4, 3).
// Factor 0: x in [-1, 1] vs [1, 7], y in [-1, 1] vs [1, 5]: corners touch -> 0.
// Factor 1: shrinks 1 and 2; cores are the point (0, 0) and the segment x in [3, 5] at y = 3;
//   nearest point (3, 3) at sqrt(18), minus 1 + 2.
// Factor 0.5: shrinks 0.5 and 1; cores [-0.5, 0.5]^2 and [2, 6] x [2, 4]; corner gap
//   (1.5, 1.5) -> sqrt(4.5), minus 0.5 + 1.
TEST(BoxDistanceTest, UpstreamRoundingFactors) {
  const OrientedBox2f small{0, 0, 0, 2, 2}, large{4, 3, 0, 6, 4};
  EXPECT_NEAR(RoundedBoxSignedDistance(small, large, 0.0f), 0.0f, 1e-6);
  EXPECT_NEAR(RoundedBoxSignedDistance(small, large, 1.0f), std::sqrt(18.0f) - 3.0f, 1e-5);
  EXPECT_NEAR(RoundedBoxSignedDistance(small, large, 0.5f), std::sqrt(4.5f) - 1.5f, 1e-5);
}

// Rotated corner-to-side: a unit square rotated by 45 deg at (0, 0) reaches x = sqrt(2)/2; a
// square x in [2, 3] is 2 - sqrt(2)/2 away.
TEST(BoxDistanceTest, RotatedCornerToSide) {
  const OrientedBox2f diamond{0, 0, kPi / 4, 1, 1}, square{2.5f, 0, 0, 1, 1};
  EXPECT_NEAR(RoundedBoxSignedDistance(diamond, square, 0.0f), 2.0f - std::sqrt(2.0f) / 2.0f, 1e-5);
}

// Far boxes pruned by the bounding circles still report their exact distance: 2x2 boxes 100 m
// apart along x with default rounding have flat facing sides, gap 98.
TEST(NearestObjectDistanceTest, FarPartnerReportsExactDistance) {
  EXPECT_NEAR(NearestOfFirst({{0, 0, 2, 2, 0}, {100, 0, 2, 2, 0}}, {1, 1}, 0.7f), 98.0f, 1e-4);
}

}  // namespace
}  // namespace trajbench::metrics
