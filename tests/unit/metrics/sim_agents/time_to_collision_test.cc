#include "server/metrics/sim_agents/time_to_collision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "server/metrics/sim_agents/scene_trajectories.h"

namespace trajbench::metrics {
namespace {

constexpr float kDt = 0.1f;

// Objects heading along +x over 3 steps, at their start position at step 1 and moving at their
// speed, so that the central-difference speed at step 1 is that speed.
struct Car {
  float x, y, length, width, speed;
};
SceneTrajectories MovingScene(const std::vector<Car>& cars) {
  SceneTrajectories scene;
  scene.num_objects = static_cast<int>(cars.size());
  scene.num_steps = 3;
  const size_t cells = cars.size() * 3;
  scene.x.resize(cells);
  scene.y.resize(cells);
  scene.z.assign(cells, 0.0f);
  scene.heading.assign(cells, 0.0f);
  scene.valid.assign(cells, 1);
  for (int o = 0; o < scene.num_objects; ++o) {
    const Car& car = cars[o];
    for (int s = 0; s < 3; ++s) {
      scene.x[scene.Index(o, s)] = car.x + car.speed * kDt * static_cast<float>(s - 1);
      scene.y[scene.Index(o, s)] = car.y;
    }
    scene.length.push_back(car.length);
    scene.width.push_back(car.width);
    scene.height.push_back(1.5f);
  }
  return scene;
}

std::vector<float> AllTimesToCollision(const SceneTrajectories& scene) {
  std::vector<float> speeds;
  ComputePlanarSpeeds(scene, kDt, &speeds);
  std::vector<float> out;
  for (int o = 0; o < scene.num_objects; ++o) out.push_back(TimeToCollision(scene, speeds, o, 1));
  return out;
}

// reference/waymo.md section 6 item 3: 4x2 cars at x = 0, 5, 10, 15 with speeds 6, 10, 3, 1.
// Gaps between consecutive cars: 5 - 2 - 2 = 1 m. Car 0 is slower than car 1 -> 5; car 1:
// 1 / (10 - 3) = 1/7; car 2: 1 / (3 - 1) = 1/2; car 3 has nothing ahead -> 5.
TEST(TimeToCollisionTest, UpstreamLineOfFourCars) {
  const std::vector<float> ttc = AllTimesToCollision(
      MovingScene({{0, 0, 4, 2, 6}, {5, 0, 4, 2, 10}, {10, 0, 4, 2, 3}, {15, 0, 4, 2, 1}}));
  ASSERT_EQ(ttc.size(), 4u);
  EXPECT_NEAR(ttc[0], 5.0f, 1e-4);
  EXPECT_NEAR(ttc[1], 1.0f / 7.0f, 1e-4);
  EXPECT_NEAR(ttc[2], 0.5f, 1e-4);
  EXPECT_NEAR(ttc[3], 5.0f, 1e-4);
}

// Upstream 3x3 grid of 1x1 squares spaced 3 m: rows along the driving direction at x = 0, 3, 6
// with speeds 10, 6, 1; columns at y = 0, 3, 6 do not overlap laterally (gap 2 m). Gap to the
// square ahead: 3 - 0.5 - 0.5 = 2 m -> 2 / (10 - 6), 2 / (6 - 1), and 5 for the front row.
TEST(TimeToCollisionTest, UpstreamGridOfSquares) {
  std::vector<Car> cars;
  const float row_speed[3] = {10, 6, 1};
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) {
      cars.push_back({3.0f * row, 3.0f * column, 1, 1, row_speed[row]});
    }
  }
  const std::vector<float> ttc = AllTimesToCollision(MovingScene(cars));
  const float expected[3] = {2.0f / 4.0f, 2.0f / 5.0f, 5.0f};
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(ttc[i], expected[i / 3], 1e-4) << "object " << i;
}

// An invalid object ahead is ignored; the next one counts: car 0 (speed 10) behind an invalid car
// at gap 1 and a valid slow car at x = 10, gap 10 - 2 - 2 = 6: 6 / (10 - 2) = 0.75.
TEST(TimeToCollisionTest, InvalidPartnerIsIgnored) {
  SceneTrajectories scene = MovingScene({{0, 0, 4, 2, 10}, {5, 0, 4, 2, 0}, {10, 0, 4, 2, 2}});
  scene.valid[scene.Index(1, 1)] = 0;
  EXPECT_NEAR(AllTimesToCollision(scene)[0], 0.75f, 1e-4);
}

// A crossing car (yaw difference 90 deg > 75 deg) is not followed.
TEST(TimeToCollisionTest, CrossingTrafficIsNotAhead) {
  SceneTrajectories scene = MovingScene({{0, 0, 4, 2, 10}, {5, 0, 4, 2, 0}});
  for (int s = 0; s < 3; ++s) scene.heading[scene.Index(1, s)] = 1.5707963f;
  EXPECT_NEAR(AllTimesToCollision(scene)[0], 5.0f, 1e-6);
}

// Small lateral overlap (> -0.5 m) counts only when the yaw difference is <= 10 deg.
// Aligned, offset 1.8 m: overlap 1.8 - 1 - 1 = -0.2, followed: gap 5 - 2 - 2 = 1, ttc 1 / 10.
// Turned by 20 deg the partner's lateral half extent is 2 sin 20 + 1 cos 20 = 1.6237:
// offset 2.4237 gives overlap -0.2 again, not followed (5); offset 1.8 gives -0.82, followed with
// gap 5 - 2 - (2 cos 20 + sin 20) = 0.7786 -> ttc 0.07786.
TEST(TimeToCollisionTest, SmallOverlapNeedsAlignment) {
  EXPECT_NEAR(AllTimesToCollision(MovingScene({{0, 0, 4, 2, 10}, {5, 1.8f, 4, 2, 0}}))[0], 0.1f,
              1e-4);
  const float yaw = 20.0f * 3.14159265f / 180.0f;
  const float half_extent = 2.0f * std::sin(yaw) + std::cos(yaw);
  for (const float offset : {1.0f + half_extent - 0.2f, 1.8f}) {
    SceneTrajectories turned = MovingScene({{0, 0, 4, 2, 10}, {5, offset, 4, 2, 0}});
    for (int s = 0; s < 3; ++s) turned.heading[turned.Index(1, s)] = yaw;
    const float gap = 5.0f - 2.0f - (2.0f * std::cos(yaw) + std::sin(yaw));
    const float expected = offset == 1.8f ? gap / 10.0f : 5.0f;
    EXPECT_NEAR(AllTimesToCollision(turned)[0], expected, 1e-4) << "offset " << offset;
  }
}

}  // namespace
}  // namespace trajbench::metrics
