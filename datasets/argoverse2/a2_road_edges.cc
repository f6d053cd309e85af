#include "datasets/argoverse2/a2_road_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace trajbench::argoverse2 {
namespace {

using Eigen::Vector2d;

constexpr double kEps = kRoadEdgeTolerance;
// Coordinates beyond this magnitude (or not finite) make a polygon unusable.
constexpr double kMaxCoordinate = 1e9;

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Box {
  Vector2d min = Vector2d::Constant(std::numeric_limits<double>::infinity());
  Vector2d max = Vector2d::Constant(-std::numeric_limits<double>::infinity());

  void Extend(const Vector2d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool Contains(const Vector2d& p) const {
    return (p.array() >= min.array() - kEps).all() && (p.array() <= max.array() + kEps).all();
  }
  bool Overlaps(const Box& other) const {
    return (other.max.array() >= min.array() - kEps).all() &&
           (other.min.array() <= max.array() + kEps).all();
  }
};

// A cleaned area outline: counter-clockwise, no repeated vertices.
struct Ring {
  std::vector<Vector2d> points;
  Box box;
};

std::optional<Ring> MakeRing(const scene::RawPolygon& area) {
  Ring ring;
  for (const Eigen::Vector3d& point : area.polygon) {
    const Vector2d p = point.head<2>();
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kMaxCoordinate) return std::nullopt;
    if (!ring.points.empty() && (p - ring.points.back()).norm() <= kEps) continue;
    ring.points.push_back(p);
  }
  while (ring.points.size() > 1 && (ring.points.front() - ring.points.back()).norm() <= kEps) {
    ring.points.pop_back();
  }
  const double area_value = scene::SignedArea(ring.points);
  if (ring.points.size() < 3 || std::abs(area_value) <= kEps * kEps) return std::nullopt;
  if (area_value < 0) std::reverse(ring.points.begin(), ring.points.end());
  for (const Vector2d& p : ring.points) ring.box.Extend(p);
  return ring;
}

// Points with ids; a point within kEps of an earlier one gets the earlier id.
class VertexPool {
 public:
  int Add(const Vector2d& p) {
    const int64_t cx = static_cast<int64_t>(std::floor(p.x() / kEps));
    const int64_t cy = static_cast<int64_t>(std::floor(p.y() / kEps));
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        const auto cell = cells_.find({cx + dx, cy + dy});
        if (cell == cells_.end()) continue;
        for (int id : cell->second) {
          if ((points_[id] - p).norm() <= kEps) return id;
        }
      }
    }
    points_.push_back(p);
    const int id = static_cast<int>(points_.size()) - 1;
    cells_[{cx, cy}].push_back(id);
    return id;
  }
  const Vector2d& at(int id) const { return points_[id]; }
  int size() const { return static_cast<int>(points_.size()); }

 private:
  std::vector<Vector2d> points_;
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> cells_;
};

struct Edge {
  int ring = 0;
  Vector2d a;
  Vector2d b;
  Box box;
};

// A piece of an edge between two pool vertices.
struct Piece {
  int ring = 0;
  int from = 0;
  int to = 0;
};

std::vector<Edge> CollectEdges(const std::vector<Ring>& rings) {
  std::vector<Edge> edges;
  for (int r = 0; r < static_cast<int>(rings.size()); ++r) {
    const std::vector<Vector2d>& points = rings[r].points;
    for (size_t i = 0; i < points.size(); ++i) {
      Edge edge{r, points[i], points[(i + 1) % points.size()], {}};
      edge.box.Extend(edge.a);
      edge.box.Extend(edge.b);
      edges.push_back(edge);
    }
  }
  return edges;
}

// Adds to `splits` the points where `other` meets the interior of `edge`, with their parameter.
void AddSplits(const Edge& edge, const Edge& other,
               std::vector<std::pair<double, Vector2d>>& splits) {
  const Vector2d r = edge.b - edge.a;
  const double length = r.norm();
  const auto interior = [length](double t) { return t * length > kEps && (1 - t) * length > kEps; };
  for (const Vector2d& q : {other.a, other.b}) {
    if (scene::PointToSegmentDistance(q, edge.a, edge.b) <= kEps) {
      const double t = (q - edge.a).dot(r) / (length * length);
      if (interior(t)) splits.emplace_back(t, q);
    }
  }
  const Vector2d s = other.b - other.a;
  const double other_length = s.norm();
  const double denominator = Cross(r, s);
  if (std::abs(denominator) <= 1e-12 * length * other_length) return;
  const double t = Cross(other.a - edge.a, s) / denominator;
  const double u = Cross(other.a - edge.a, r) / denominator;
  if (interior(t) && u * other_length >= -kEps && (u - 1) * other_length <= kEps) {
    splits.emplace_back(t, edge.a + t * r);
  }
}

std::vector<Piece> SplitEdges(const std::vector<Edge>& edges, VertexPool& pool) {
  std::vector<Piece> pieces;
  for (size_t e = 0; e < edges.size(); ++e) {
    std::vector<std::pair<double, Vector2d>> splits = {{0.0, edges[e].a}, {1.0, edges[e].b}};
    for (size_t f = 0; f < edges.size(); ++f) {
      if (f != e && edges[e].box.Overlaps(edges[f].box)) AddSplits(edges[e], edges[f], splits);
    }
    std::sort(splits.begin(), splits.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    int previous = pool.Add(splits.front().second);
    for (size_t i = 1; i < splits.size(); ++i) {
      const int next = pool.Add(splits[i].second);
      if (next != previous) pieces.push_back({edges[e].ring, previous, next});
      previous = next;
    }
  }
  return pieces;
}

double DistanceToRing(const Vector2d& p, const Ring& ring) {
  double distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < ring.points.size(); ++i) {
    distance =
        std::min(distance, scene::PointToSegmentDistance(
                               p, ring.points[i], ring.points[(i + 1) % ring.points.size()]));
  }
  return distance;
}

bool StrictlyInside(const Vector2d& p, const Ring& ring) {
  return ring.box.Contains(p) && scene::PointInPolygon(p, ring.points) &&
         DistanceToRing(p, ring) > kEps;
}

// The pieces on the union's boundary: outside every other ring, and not shared by rings on both
// sides; a piece present several times in one direction is kept once.
std::vector<Piece> BoundaryPieces(const std::vector<Piece>& pieces, const std::vector<Ring>& rings,
                                  const VertexPool& pool) {
  struct Uses {
    int forward = 0;
    int backward = 0;
    int first = 0;
  };
  std::map<std::pair<int, int>, Uses> uses;
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) {
    const Piece& piece = pieces[i];
    const Vector2d mid = 0.5 * (pool.at(piece.from) + pool.at(piece.to));
    bool covered = false;
    for (int r = 0; r < static_cast<int>(rings.size()) && !covered; ++r) {
      covered = r != piece.ring && StrictlyInside(mid, rings[r]);
    }
    if (covered) continue;
    const bool forward = piece.from < piece.to;
    const auto [it, inserted] =
        uses.try_emplace({std::min(piece.from, piece.to), std::max(piece.from, piece.to)});
    if (inserted) it->second.first = i;
    ++(forward ? it->second.forward : it->second.backward);
  }
  std::vector<Piece> kept;
  for (const auto& [key, use] : uses) {
    if (use.forward == 0 || use.backward == 0) kept.push_back(pieces[use.first]);
  }
  return kept;
}

// Chains directed pieces into closed loops, taking the leftmost continuation at each vertex.
std::vector<scene::Polyline> ChainLoops(const std::vector<Piece>& pieces, const VertexPool& pool) {
  std::vector<std::vector<int>> outgoing(pool.size());
  for (int i = 0; i < static_cast<int>(pieces.size()); ++i) outgoing[pieces[i].from].push_back(i);
  std::vector<bool> used(pieces.size(), false);
  std::vector<scene::Polyline> loops;
  for (int start = 0; start < static_cast<int>(pieces.size()); ++start) {
    if (used[start]) continue;
    used[start] = true;
    std::vector<Vector2d> points = {pool.at(pieces[start].from)};
    int current = start;
    while (pieces[current].to != pieces[start].from) {
      const int vertex = pieces[current].to;
      const Vector2d incoming = pool.at(vertex) - pool.at(pieces[current].from);
      int best = -1;
      double best_turn = -std::numeric_limits<double>::infinity();
      for (int candidate : outgoing[vertex]) {
        if (used[candidate]) continue;
        const Vector2d out = pool.at(pieces[candidate].to) - pool.at(vertex);
        const double turn = std::atan2(Cross(incoming, out), incoming.dot(out));
        if (turn > best_turn) {
          best_turn = turn;
          best = candidate;
        }
      }
      points.push_back(pool.at(vertex));
      if (best < 0) break;
      used[best] = true;
      current = best;
    }
    if (points.size() < 3) continue;
    points.push_back(points.front());
    loops.emplace_back(std::move(points));
  }
  return loops;
}

}  // namespace

std::vector<scene::Polyline> RoadEdgesFromDrivableAreas(
    const std::vector<scene::RawPolygon>& areas) {
  std::vector<Ring> rings;
  for (const scene::RawPolygon& area : areas) {
    if (std::optional<Ring> ring = MakeRing(area)) rings.push_back(*std::move(ring));
  }
  VertexPool pool;
  const std::vector<Piece> pieces = SplitEdges(CollectEdges(rings), pool);
  return ChainLoops(BoundaryPieces(pieces, rings, pool), pool);
}

}  // namespace trajbench::argoverse2
