#include "server/metrics/sim_agents/box_distance.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace trajbench::metrics {
namespace {

struct Vec2 {
  float x, y;
};

// Corners of a core box centred at `centre`, in order around the rectangle.
std::array<Vec2, 4> Corners(Vec2 centre, const CoreBox2f& box) {
  const float lx = box.axis_x * box.half_length, ly = box.axis_y * box.half_length;
  const float wx = -box.axis_y * box.half_width, wy = box.axis_x * box.half_width;
  return {
      Vec2{centre.x + lx + wx, centre.y + ly + wy}, Vec2{centre.x - lx + wx, centre.y - ly + wy},
      Vec2{centre.x - lx - wx, centre.y - ly - wy}, Vec2{centre.x + lx - wx, centre.y + ly - wy}};
}

float SquaredPointSegmentDistance(Vec2 p, Vec2 s, Vec2 e) {
  const float ex = e.x - s.x, ey = e.y - s.y;
  const float px = p.x - s.x, py = p.y - s.y;
  const float length_squared = ex * ex + ey * ey;
  float t = length_squared > 0.0f ? (px * ex + py * ey) / length_squared : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  const float dx = px - t * ex, dy = py - t * ey;
  return dx * dx + dy * dy;
}

// Half extent of a box projected on the unit direction (nx, ny).
float ProjectedHalfExtent(const CoreBox2f& box, float nx, float ny) {
  return box.half_length * std::fabs(nx * box.axis_x + ny * box.axis_y) +
         box.half_width * std::fabs(-nx * box.axis_y + ny * box.axis_x);
}

}  // namespace

CoreBox2f MakeCoreBox(float heading, float length, float width, float corner_rounding_factor) {
  CoreBox2f box;
  box.axis_x = std::cos(heading);
  box.axis_y = std::sin(heading);
  box.radius = std::min(length, width) * corner_rounding_factor / 2.0f;
  box.half_length = (length - 2.0f * box.radius) / 2.0f;
  box.half_width = (width - 2.0f * box.radius) / 2.0f;
  return box;
}

// Separating axes: the boxes overlap (or touch) exactly when no axis of either box separates
// them; then the signed distance is minus the penetration depth, which equals the largest
// (non-positive) gap over the four axes. Apart, the distance is the smallest corner-to-edge
// distance in either direction.
float CoreBoxSignedDistance(float offset_x, float offset_y, const CoreBox2f& a,
                            const CoreBox2f& b) {
  const std::array<Vec2, 4> axes = {Vec2{a.axis_x, a.axis_y}, Vec2{-a.axis_y, a.axis_x},
                                    Vec2{b.axis_x, b.axis_y}, Vec2{-b.axis_y, b.axis_x}};
  float largest_gap = -INFINITY;
  for (const Vec2& n : axes) {
    const float gap = std::fabs(n.x * offset_x + n.y * offset_y) -
                      ProjectedHalfExtent(a, n.x, n.y) - ProjectedHalfExtent(b, n.x, n.y);
    largest_gap = std::max(largest_gap, gap);
  }
  if (!(largest_gap > 0.0f)) return largest_gap - a.radius - b.radius;
  const std::array<Vec2, 4> ca = Corners(Vec2{0.0f, 0.0f}, a);
  const std::array<Vec2, 4> cb = Corners(Vec2{offset_x, offset_y}, b);
  float best = INFINITY;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    for (int k = 0; k < 4; ++k) {
      best = std::min(best, SquaredPointSegmentDistance(ca[k], cb[i], cb[j]));
      best = std::min(best, SquaredPointSegmentDistance(cb[k], ca[i], ca[j]));
    }
  }
  return std::sqrt(best) - a.radius - b.radius;
}

float RoundedBoxSignedDistance(const OrientedBox2f& a, const OrientedBox2f& b,
                               float corner_rounding_factor) {
  return CoreBoxSignedDistance(b.x - a.x, b.y - a.y,
                               MakeCoreBox(a.heading, a.length, a.width, corner_rounding_factor),
                               MakeCoreBox(b.heading, b.length, b.width, corner_rounding_factor));
}

}  // namespace trajbench::metrics
