#include "server/metrics/sim_agents/nearest_object_distance.h"

#include <cmath>

namespace trajbench::metrics {
namespace {

// Slack on the pruning bound so that float rounding of the bound never skips the true minimum.
constexpr float kPruneSlack = 1e-2f;

}  // namespace

RoundedBoxShapes ComputeRoundedBoxShapes(const SceneTrajectories& scene,
                                         float corner_rounding_factor) {
  RoundedBoxShapes shapes;
  shapes.rounding_radius.resize(scene.num_objects);
  shapes.bounding_radius.resize(scene.num_objects);
  for (int o = 0; o < scene.num_objects; ++o) {
    const CoreBox2f core =
        MakeCoreBox(0.0f, scene.length[o], scene.width[o], corner_rounding_factor);
    shapes.rounding_radius[o] = core.radius;
    shapes.bounding_radius[o] = std::hypot(core.half_length, core.half_width) + core.radius;
  }
  return shapes;
}

// Two passes: the partner with the nearest centre gives a first exact distance, which then prunes
// every partner whose lower bound (centre distance minus both bounding radii) cannot beat it.
float DistanceToNearestObject(const SceneTrajectories& scene, const RoundedBoxShapes& shapes,
                              int object, int step, float corner_rounding_factor) {
  const size_t self = scene.Index(object, step);
  if (!scene.valid[self]) return kSentinelDistance;
  const float x = scene.x[self], y = scene.y[self];
  int closest = -1;
  float closest_squared = INFINITY;
  for (int other = 0; other < scene.num_objects; ++other) {
    const size_t k = scene.Index(other, step);
    if (other == object || !scene.valid[k]) continue;
    const float dx = scene.x[k] - x, dy = scene.y[k] - y;
    if (dx * dx + dy * dy < closest_squared) {
      closest_squared = dx * dx + dy * dy;
      closest = other;
    }
  }
  if (closest < 0) return kSentinelDistance;
  const CoreBox2f self_box = MakeCoreBox(scene.heading[self], scene.length[object],
                                         scene.width[object], corner_rounding_factor);
  auto exact = [&](int other) {
    const size_t k = scene.Index(other, step);
    const CoreBox2f other_box = MakeCoreBox(scene.heading[k], scene.length[other],
                                            scene.width[other], corner_rounding_factor);
    return CoreBoxSignedDistance(scene.x[k] - x, scene.y[k] - y, self_box, other_box);
  };
  float best = exact(closest);
  for (int other = 0; other < scene.num_objects; ++other) {
    const size_t k = scene.Index(other, step);
    if (other == object || other == closest || !scene.valid[k]) continue;
    const float dx = scene.x[k] - x, dy = scene.y[k] - y;
    const float reach =
        best + shapes.bounding_radius[object] + shapes.bounding_radius[other] + kPruneSlack;
    if (reach < 0.0f || dx * dx + dy * dy > reach * reach) continue;
    const float distance = exact(other);
    if (distance < best) best = distance;
  }
  return best;
}

}  // namespace trajbench::metrics
