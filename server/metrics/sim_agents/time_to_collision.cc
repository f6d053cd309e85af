#include "server/metrics/sim_agents/time_to_collision.h"

#include <cmath>
#include <limits>

namespace trajbench::metrics {
namespace {

const float kMaximumHeadingDifference = static_cast<float>(75.0 * M_PI / 180.0);
const float kMaximumHeadingDifferenceForSmallOverlap = static_cast<float>(10.0 * M_PI / 180.0);
constexpr float kSmallOverlapThreshold = 0.5f;
// Slack on the pruning bounds so that float rounding never drops a candidate.
constexpr float kPruneSlack = 1e-2f;

}  // namespace

void ComputePlanarSpeeds(const SceneTrajectories& scene, float dt, std::vector<float>* speeds) {
  speeds->assign(scene.x.size(), std::numeric_limits<float>::quiet_NaN());
  for (int o = 0; o < scene.num_objects; ++o) {
    for (int s = 1; s + 1 < scene.num_steps; ++s) {
      const size_t prev = scene.Index(o, s - 1), next = scene.Index(o, s + 1);
      const float dx = (scene.x[next] - scene.x[prev]) / 2.0f;
      const float dy = (scene.y[next] - scene.y[prev]) / 2.0f;
      (*speeds)[scene.Index(o, s)] = std::sqrt(dx * dx + dy * dy) / dt;
    }
  }
}

// The gaps follow the reference: the partner's extent along and across the ego's axes is
// (L/2 |cos d| + W/2 |sin d|, L/2 |sin d| + W/2 |cos d|) for the yaw difference d, which never
// exceeds the partner's half diagonal; that bound prunes partners before any trigonometry.
float TimeToCollision(const SceneTrajectories& scene, const std::vector<float>& planar_speeds,
                      int object, int step) {
  const size_t ego = scene.Index(object, step);
  const float ego_yaw = scene.heading[ego];
  const float cos_yaw = std::cos(ego_yaw), sin_yaw = std::sin(ego_yaw);
  const float ego_half_length = scene.length[object] / 2.0f;
  const float ego_half_width = scene.width[object] / 2.0f;
  float best_gap = std::numeric_limits<float>::infinity();
  int best_other = -1;
  for (int other = 0; other < scene.num_objects; ++other) {
    // The ego itself is never ahead: its own gap is minus its length.
    if (other == object) continue;
    const size_t k = scene.Index(other, step);
    if (!scene.valid[k]) continue;
    const float yaw_difference = std::fabs(scene.heading[k] - ego_yaw);
    if (!(yaw_difference <= kMaximumHeadingDifference)) continue;
    const float dx = scene.x[k] - scene.x[ego], dy = scene.y[k] - scene.y[ego];
    const float along = cos_yaw * dx + sin_yaw * dy;
    const float across = -sin_yaw * dx + cos_yaw * dy;
    const float half_diagonal = std::sqrt(scene.length[other] * scene.length[other] +
                                          scene.width[other] * scene.width[other]) /
                                2.0f;
    if (!(along - ego_half_length + kPruneSlack > 0.0f)) continue;
    if (!(std::fabs(across) - ego_half_width - half_diagonal - kPruneSlack < 0.0f)) continue;
    if (along - ego_half_length - half_diagonal - kPruneSlack > best_gap) continue;
    const float abs_cos = std::fabs(std::cos(yaw_difference));
    const float abs_sin = std::fabs(std::sin(yaw_difference));
    const float other_half_length = scene.length[other] / 2.0f;
    const float other_half_width = scene.width[other] / 2.0f;
    const float long_offset = other_half_length * abs_cos + other_half_width * abs_sin;
    const float lat_offset = other_half_length * abs_sin + other_half_width * abs_cos;
    const float gap = along - ego_half_length - long_offset;
    const float lateral_overlap = std::fabs(across) - ego_half_width - lat_offset;
    const bool ahead = gap > 0.0f && lateral_overlap < 0.0f &&
                       (lateral_overlap < -kSmallOverlapThreshold ||
                        yaw_difference <= kMaximumHeadingDifferenceForSmallOverlap);
    if (ahead && gap < best_gap) {
      best_gap = gap;
      best_other = other;
    }
  }
  if (best_other < 0) return kMaximumTimeToCollision;
  const float relative_speed = planar_speeds[ego] - planar_speeds[scene.Index(best_other, step)];
  if (!(relative_speed > 0.0f)) return kMaximumTimeToCollision;
  return std::fmin(best_gap / relative_speed, kMaximumTimeToCollision);
}

}  // namespace trajbench::metrics
