// Test helper: field-by-field comparison of two homogenized scenes, reporting the first
// difference with its path (e.g. "input.agents[2].positions step 7 x").
//
// Per-step values are compared only at valid steps (the scene contract leaves the others
// unspecified); the validity masks themselves must match. Doubles are compared bit for bit
// (so -0.0 differs from 0.0), except map polyline points and map piece control points, which may
// differ by up to `map_tolerance` metres per coordinate.
#ifndef TRAJBENCH_TESTS_UNIT_CACHE_SCENE_EQUALITY_H_
#define TRAJBENCH_TESTS_UNIT_CACHE_SCENE_EQUALITY_H_

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/scene.h"

namespace trajbench::cache::testing {

class SceneComparison {
 public:
  explicit SceneComparison(double map_tolerance) : map_tolerance_(map_tolerance) {}

  ::testing::AssertionResult Compare(const scene::Scene& a, const scene::Scene& b) {
    CompareInput("input", a.input, b.input);
    CompareTruth("truth", a.truth, b.truth);
    return Result();
  }

  ::testing::AssertionResult CompareInputs(const scene::SceneInput& a, const scene::SceneInput& b) {
    CompareInput("input", a, b);
    return Result();
  }

 private:
  ::testing::AssertionResult Result() const {
    if (difference_.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << difference_;
  }

  void Fail(const std::string& what) {
    if (difference_.empty()) difference_ = what;
  }

  void Exact(const std::string& path, double a, double b) {
    if (std::bit_cast<uint64_t>(a) != std::bit_cast<uint64_t>(b)) {
      Fail(absl::StrCat(path, ": ", a, " vs ", b, " (bits differ)"));
    }
  }

  void Near(const std::string& path, double a, double b, double tolerance) {
    if (tolerance == 0.0) {
      Exact(path, a, b);
    } else if (!(std::fabs(a - b) <= tolerance)) {
      Fail(absl::StrCat(path, ": ", a, " vs ", b, " differ by more than ", tolerance));
    }
  }

  template <typename T>
  void Same(const std::string& path, const T& a, const T& b) {
    if (!(a == b)) Fail(absl::StrCat(path, ": values differ"));
  }

  void Sizes(const std::string& path, size_t a, size_t b) {
    if (a != b) Fail(absl::StrCat(path, ": size ", a, " vs ", b));
  }

  void Steps(const std::string& path, const scene::StepPoints& pa, const scene::StepPoints& pb,
             const scene::StepPoints& va, const scene::StepPoints& vb, const Eigen::VectorXd& ha,
             const Eigen::VectorXd& hb, const scene::StepMask& ma, const scene::StepMask& mb) {
    Sizes(path + ".valid", ma.size(), mb.size());
    Sizes(path + ".positions", pa.rows(), pb.rows());
    Sizes(path + ".velocities", va.rows(), vb.rows());
    Sizes(path + ".headings", ha.size(), hb.size());
    if (!difference_.empty()) return;
    for (Eigen::Index t = 0; t < ma.size(); ++t) {
      const std::string step = absl::StrCat(" step ", t);
      if (ma[t] != mb[t]) Fail(absl::StrCat(path, ".valid", step, " differs"));
      if (!ma[t] || !mb[t]) continue;
      Exact(absl::StrCat(path, ".positions", step, " x"), pa(t, 0), pb(t, 0));
      Exact(absl::StrCat(path, ".positions", step, " y"), pa(t, 1), pb(t, 1));
      Exact(absl::StrCat(path, ".velocities", step, " x"), va(t, 0), vb(t, 0));
      Exact(absl::StrCat(path, ".velocities", step, " y"), va(t, 1), vb(t, 1));
      Exact(absl::StrCat(path, ".headings", step), ha[t], hb[t]);
    }
  }

  void Piece(const std::string& path, const scene::BernsteinPiece& a,
             const scene::BernsteinPiece& b, double tolerance) {
    Sizes(path + ".control_points rows", a.control_points.rows(), b.control_points.rows());
    if (!difference_.empty()) return;
    for (Eigen::Index r = 0; r < a.control_points.rows(); ++r) {
      for (int c = 0; c < 2; ++c) {
        Near(absl::StrCat(path, ".control_points(", r, ", ", c, ")"), a.control_points(r, c),
             b.control_points(r, c), tolerance);
      }
    }
    Exact(path + ".s0", a.s0, b.s0);
    Exact(path + ".s1", a.s1, b.s1);
  }

  void Elements(const std::string& path, const std::vector<scene::MapElement>& a,
                const std::vector<scene::MapElement>& b) {
    Sizes(path, a.size(), b.size());
    if (!difference_.empty()) return;
    for (size_t e = 0; e < a.size(); ++e) {
      const std::string element = absl::StrCat(path, "[", e, "]");
      Same(element + ".id", a[e].id, b[e].id);
      Same(element + ".type", a[e].type, b[e].type);
      const auto& pa = a[e].polyline.points();
      const auto& pb = b[e].polyline.points();
      Sizes(element + ".polyline", pa.size(), pb.size());
      Sizes(element + ".pieces", a[e].pieces.size(), b[e].pieces.size());
      if (!difference_.empty()) return;
      for (size_t p = 0; p < pa.size(); ++p) {
        Near(absl::StrCat(element, ".polyline[", p, "].x"), pa[p].x(), pb[p].x(), map_tolerance_);
        Near(absl::StrCat(element, ".polyline[", p, "].y"), pa[p].y(), pb[p].y(), map_tolerance_);
      }
      for (size_t p = 0; p < a[e].pieces.size(); ++p) {
        Piece(absl::StrCat(element, ".pieces[", p, "]"), a[e].pieces[p], b[e].pieces[p],
              map_tolerance_);
      }
    }
  }

  void CompareInput(const std::string& path, const scene::SceneInput& a,
                    const scene::SceneInput& b) {
    Same(path + ".scene_id", a.scene_id, b.scene_id);
    Same(path + ".source", a.source, b.source);
    Exact(path + ".dt", a.dt, b.dt);
    Same(path + ".current_step", a.current_step, b.current_step);
    Same(path + ".num_history_steps", a.num_history_steps, b.num_history_steps);
    Same(path + ".target_agents", a.target_agents, b.target_agents);
    Sizes(path + ".agents", a.agents.size(), b.agents.size());
    if (!difference_.empty()) return;
    for (size_t i = 0; i < a.agents.size(); ++i) {
      const scene::AgentHistory& x = a.agents[i];
      const scene::AgentHistory& y = b.agents[i];
      const std::string agent = absl::StrCat(path, ".agents[", i, "]");
      Same(agent + ".id", x.id, y.id);
      Same(agent + ".native_id", x.native_id, y.native_id);
      Same(agent + ".type", x.type, y.type);
      Steps(agent, x.positions, y.positions, x.velocities, y.velocities, x.headings, y.headings,
            x.valid, y.valid);
      Piece(agent + ".history_curve", x.history_curve, y.history_curve, 0.0);
    }
    Elements(path + ".map", a.map, b.map);
  }

  void CompareTruth(const std::string& path, const scene::SceneTruth& a,
                    const scene::SceneTruth& b) {
    Same(path + ".num_future_steps", a.num_future_steps, b.num_future_steps);
    Same(path + ".evaluated_agents", a.evaluated_agents, b.evaluated_agents);
    Sizes(path + ".agents", a.agents.size(), b.agents.size());
    if (!difference_.empty()) return;
    for (size_t i = 0; i < a.agents.size(); ++i) {
      const scene::AgentFuture& x = a.agents[i];
      const scene::AgentFuture& y = b.agents[i];
      const std::string agent = absl::StrCat(path, ".agents[", i, "]");
      Steps(agent, x.positions, y.positions, x.velocities, y.velocities, x.headings, y.headings,
            x.valid, y.valid);
      Exact(agent + ".length", x.length, y.length);
      Exact(agent + ".width", x.width, y.width);
      Exact(agent + ".height", x.height, y.height);
    }
    Elements(path + ".map.road_edges", a.map.road_edges, b.map.road_edges);
    Elements(path + ".map.drivable_area_boundaries", a.map.drivable_area_boundaries,
             b.map.drivable_area_boundaries);
    Elements(path + ".map.signal_lanes", a.map.signal_lanes, b.map.signal_lanes);
    Sizes(path + ".map.traffic_lights", a.map.traffic_lights.size(), b.map.traffic_lights.size());
    if (!difference_.empty()) return;
    for (size_t t = 0; t < a.map.traffic_lights.size(); ++t) {
      const auto& la = a.map.traffic_lights[t];
      const auto& lb = b.map.traffic_lights[t];
      const std::string step = absl::StrCat(path, ".map.traffic_lights[", t, "]");
      Sizes(step, la.size(), lb.size());
      if (!difference_.empty()) return;
      for (size_t l = 0; l < la.size(); ++l) {
        const std::string light = absl::StrCat(step, "[", l, "]");
        Same(light + ".lane_id", la[l].lane_id, lb[l].lane_id);
        Same(light + ".state", la[l].state, lb[l].state);
        Same(light + ".stop_point present", la[l].stop_point.has_value(),
             lb[l].stop_point.has_value());
        if (la[l].stop_point.has_value() && lb[l].stop_point.has_value()) {
          Exact(light + ".stop_point x", la[l].stop_point->x(), lb[l].stop_point->x());
          Exact(light + ".stop_point y", la[l].stop_point->y(), lb[l].stop_point->y());
        }
      }
    }
  }

  double map_tolerance_;
  std::string difference_;
};

// Bit-exact everywhere but the map geometry, which may differ by up to `map_tolerance` [m].
inline ::testing::AssertionResult ScenesEqual(const scene::Scene& expected,
                                              const scene::Scene& actual,
                                              double map_tolerance = 0.0) {
  return SceneComparison(map_tolerance).Compare(expected, actual);
}

inline ::testing::AssertionResult SceneInputsEqual(const scene::SceneInput& expected,
                                                   const scene::SceneInput& actual,
                                                   double map_tolerance = 0.0) {
  return SceneComparison(map_tolerance).CompareInputs(expected, actual);
}

}  // namespace trajbench::cache::testing

#endif  // TRAJBENCH_TESTS_UNIT_CACHE_SCENE_EQUALITY_H_
