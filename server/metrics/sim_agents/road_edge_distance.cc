#include "server/metrics/sim_agents/road_edge_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/metrics/sim_agents/box_tree.h"

namespace trajbench::metrics {
namespace {

// z differences count three times as much when choosing the nearest segment (overpasses).
constexpr float kZStretch = 3.0f;
// A polyline whose first and last points are closer than this (squared, m^2) is a closed loop.
constexpr float kCyclicToleranceSquared = 1.0f;
// Slack on the search's pruning bound (metres) against float rounding.
constexpr float kSearchSlack = 1e-3f;

float Sign(float value) {
  if (value > 0.0f) return 1.0f;
  if (value < 0.0f) return -1.0f;
  return value;  // zero (or NaN) stays as is
}

// Divides, or gives 0 for a zero denominator (the reference's divide_no_nan).
float DivideNoNan(float numerator, float denominator) {
  return denominator == 0.0f ? 0.0f : numerator / denominator;
}

struct Segment {
  Eigen::Vector3f start;
  Eigen::Vector3f start_to_end;
  float inverse_length_squared = 0.0f;  // 1 / |start_to_end (2D)|^2, 0 for a point
  // The neighbours whose side signs decide beyond the start / the end of this segment. Where the
  // reference has no usable neighbour (an open end, or a cyclic end it does not wrap, quirk 5)
  // this is the segment itself, which leaves its own side sign.
  int prior = 0;
  int next = 0;
};

}  // namespace

struct RoadEdgeIndex::Impl {
  std::vector<Segment> segments;  // in polyline order, then along each polyline
  BoxTree tree;

  // The nearest segment by stretched 3D distance (ties: lowest index).
  struct Nearest {
    int segment = -1;
    float distance_squared = std::numeric_limits<float>::infinity();
  };

  // Squared stretched 3D distance, with the projection parameter from a precomputed inverse
  // squared length (the search only ranks segments; the winner's value is recomputed with the
  // reference's arithmetic).
  float SquaredStretchedDistance(const Eigen::Vector3f& point, const Segment& segment) const {
    const float px = point.x() - segment.start.x(), py = point.y() - segment.start.y();
    const float pz = point.z() - segment.start.z();
    const Eigen::Vector3f& se = segment.start_to_end;
    const float t =
        std::clamp((px * se.x() + py * se.y()) * segment.inverse_length_squared, 0.0f, 1.0f);
    const float dx = px - se.x() * t, dy = py - se.y() * t, dz = (pz - se.z() * t) * kZStretch;
    return dx * dx + dy * dy + dz * dz;
  }

  float SideSign(const Eigen::Vector3f& point, const Segment& segment) const {
    const float px = point.x() - segment.start.x(), py = point.y() - segment.start.y();
    return Sign(px * segment.start_to_end.y() - py * segment.start_to_end.x());
  }

  // The nearest segment of each of n points lying within `radius` of (centre_x, centre_y): one
  // tree search around the centre serves all of them (a subtree whose box is farther than the
  // worst point's best plus the radius from the centre holds no nearer segment for any point).
  template <int n>
  void FindNearest(const Eigen::Vector3f (&points)[n], float centre_x, float centre_y, float radius,
                   Nearest (&nearest)[n]) const {
    auto visit = [&](int index) {
      for (int i = 0; i < n; ++i) {
        const float d = SquaredStretchedDistance(points[i], segments[index]);
        // The first segment visited is taken whatever its distance, so that a query whose
        // distances overflow to inf or NaN (coordinates near the float range) still has one.
        if (nearest[i].segment < 0 || d < nearest[i].distance_squared ||
            (d == nearest[i].distance_squared && index < nearest[i].segment)) {
          nearest[i].distance_squared = d;
          nearest[i].segment = index;
        }
      }
    };
    auto farthest_best = [&] {
      float worst = 0.0f;
      for (int i = 0; i < n; ++i) worst = std::max(worst, nearest[i].distance_squared);
      return std::sqrt(worst);
    };
    tree.VisitNear(centre_x, centre_y, kSearchSlack + radius, visit, farthest_best);
  }

  // The signed 2D distance to the chosen segment, with the reference's arithmetic.
  float SignedDistanceTo(const Eigen::Vector3f& point, int segment_index) const {
    const Segment& segment = segments[segment_index];
    const Eigen::Vector3f start_to_point = point - segment.start;
    const Eigen::Vector3f& se = segment.start_to_end;
    const float t = DivideNoNan(start_to_point.x() * se.x() + start_to_point.y() * se.y(),
                                se.x() * se.x() + se.y() * se.y());
    const float tc = std::clamp(t, 0.0f, 1.0f);
    const float dx = start_to_point.x() - se.x() * tc;
    const float dy = start_to_point.y() - se.y() * tc;
    const float distance_2d = std::sqrt(dx * dx + dy * dy);
    const float side = SideSign(point, segment);
    float sign = side;
    // Beyond an end, a convex corner (left turn of the polyline) takes the larger of the two
    // side signs, a concave one the smaller.
    auto corner_sign = [&](const Segment& first, const Segment& second, float neighbour_side) {
      const float turn = first.start_to_end.x() * second.start_to_end.y() -
                         first.start_to_end.y() * second.start_to_end.x();
      return turn > 0.0f ? std::max(side, neighbour_side) : std::min(side, neighbour_side);
    };
    if (t < 0.0f) {
      const Segment& prior = segments[segment.prior];
      sign = corner_sign(prior, segment, SideSign(point, prior));
    } else if (t > 1.0f) {
      const Segment& next = segments[segment.next];
      sign = corner_sign(segment, next, SideSign(point, next));
    }
    return sign * distance_2d;
  }
};

absl::StatusOr<RoadEdgeIndex> RoadEdgeIndex::Create(const std::vector<Polyline3f>& road_edges,
                                                    const FeatureOptions& options) {
  size_t longest = 0;
  for (const Polyline3f& polyline : road_edges) {
    if (polyline.size() >= 2) longest = std::max(longest, polyline.size());
  }
  if (longest == 0) {
    return absl::InvalidArgumentError(
        "road edges: no polyline with at least 2 points (the road-edge feature needs one)");
  }
  auto impl = std::make_unique<Impl>();
  std::vector<ItemBox> boxes;
  for (size_t p = 0; p < road_edges.size(); ++p) {
    const Polyline3f& polyline = road_edges[p];
    if (polyline.size() < 2) continue;
    for (const Eigen::Vector3f& point : polyline) {
      if (!point.allFinite()) {
        return absl::InvalidArgumentError(
            absl::StrCat("road edge ", p, ": non-finite point coordinates"));
      }
    }
    const bool cyclic =
        (polyline.front() - polyline.back()).squaredNorm() < kCyclicToleranceSquared;
    // Quirk 5: the reference wraps around only for polylines as long as the longest one.
    const bool wraps =
        cyclic && (!options.road_edge_cyclic_longest_only || polyline.size() == longest);
    const int first = static_cast<int>(impl->segments.size());
    const int count = static_cast<int>(polyline.size()) - 1;
    for (int i = 0; i < count; ++i) {
      Segment segment;
      segment.start = polyline[i];
      segment.start_to_end = polyline[i + 1] - polyline[i];
      const float length_squared = segment.start_to_end.head<2>().squaredNorm();
      segment.inverse_length_squared = length_squared > 0.0f ? 1.0f / length_squared : 0.0f;
      segment.prior = i > 0 ? first + i - 1 : (wraps ? first + count - 1 : first + i);
      segment.next = i + 1 < count ? first + i + 1 : (wraps ? first : first + i);
      impl->segments.push_back(segment);
      const Eigen::Vector3f end = polyline[i + 1];
      boxes.push_back(
          ItemBox{std::min(segment.start.x(), end.x()), std::min(segment.start.y(), end.y()),
                  std::max(segment.start.x(), end.x()), std::max(segment.start.y(), end.y())});
    }
  }
  impl->tree = BoxTree(boxes);
  return RoadEdgeIndex(std::move(impl));
}

RoadEdgeIndex::RoadEdgeIndex(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RoadEdgeIndex::RoadEdgeIndex(RoadEdgeIndex&&) noexcept = default;
RoadEdgeIndex& RoadEdgeIndex::operator=(RoadEdgeIndex&&) noexcept = default;
RoadEdgeIndex::~RoadEdgeIndex() = default;

float RoadEdgeIndex::SignedDistance(const Eigen::Vector3f& point) const {
  if (!point.allFinite()) return std::numeric_limits<float>::quiet_NaN();
  const Eigen::Vector3f points[1] = {point};
  Impl::Nearest nearest[1];
  impl_->FindNearest(points, point.x(), point.y(), 0.0f, nearest);
  return impl_->SignedDistanceTo(point, nearest[0].segment);
}

float RoadEdgeIndex::BoxSignedDistance(float x, float y, float z, float heading, float length,
                                       float width, float height) const {
  const float c = std::cos(heading), s = std::sin(heading);
  const float half_length = length / 2.0f, half_width = width / 2.0f;
  const float bottom = z - height / 2.0f;
  Eigen::Vector3f corners[4];
  int k = 0;
  for (const float along : {half_length, -half_length}) {
    for (const float across : {half_width, -half_width}) {
      corners[k++] =
          Eigen::Vector3f(c * along - s * across + x, s * along + c * across + y, bottom);
    }
  }
  for (const Eigen::Vector3f& corner : corners) {
    if (!corner.allFinite()) return std::numeric_limits<float>::quiet_NaN();
  }
  // Corners lie within the half diagonal of the centre (plus rounding).
  const float radius = std::sqrt(half_length * half_length + half_width * half_width) * 1.001f;
  Impl::Nearest nearest[4];
  impl_->FindNearest(corners, x, y, radius, nearest);
  float value = -std::numeric_limits<float>::infinity();
  for (int i = 0; i < 4; ++i) {
    value = std::max(value, impl_->SignedDistanceTo(corners[i], nearest[i].segment));
  }
  return value;
}

}  // namespace trajbench::metrics
