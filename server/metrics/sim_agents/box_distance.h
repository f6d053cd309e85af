// Signed distance between two rounded rectangles in the plane, the pair value of the Sim Agents
// "distance to nearest object" feature (reference/waymo.md section 4).
//
// A box is rounded by shrinking it by s = min(length, width) * factor / 2 on every side (the core
// box) and inflating the core by a disc of radius s. The distance of two rounded boxes is the
// signed distance between their cores (positive gap when apart, minus the penetration depth when
// they overlap) minus both radii. Factor 0 is the plain rectangle; the reference uses 0.7.
// Float32 because the reference computes the feature in float32.
#ifndef TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_DISTANCE_H_
#define TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_DISTANCE_H_

namespace trajbench::metrics {

inline constexpr float kCornerRoundingFactor = 0.7f;

struct OrientedBox2f {
  float x = 0.0f;  // centre
  float y = 0.0f;
  float heading = 0.0f;  // radians, direction of the length axis
  float length = 0.0f;
  float width = 0.0f;
};

float RoundedBoxSignedDistance(const OrientedBox2f& a, const OrientedBox2f& b,
                               float corner_rounding_factor = kCornerRoundingFactor);

// The same distance with the trigonometry and the rounding already done: centre offset
// (b - a), unit axes and core half extents of each box, and the two rounding radii.
struct CoreBox2f {
  float axis_x = 1.0f;  // unit length-axis direction (cos, sin)
  float axis_y = 0.0f;
  float half_length = 0.0f;
  float half_width = 0.0f;
  float radius = 0.0f;  // the rounding radius s
};
CoreBox2f MakeCoreBox(float heading, float length, float width, float corner_rounding_factor);
float CoreBoxSignedDistance(float offset_x, float offset_y, const CoreBox2f& a, const CoreBox2f& b);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_SIM_AGENTS_BOX_DISTANCE_H_
