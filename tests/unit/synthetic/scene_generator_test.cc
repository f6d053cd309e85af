#include "datasets/synthetic/scene_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "datasets/scene/raw_scene.h"
#include "tests/unit/synthetic/scene_checks.h"

namespace trajbench::synthetic {
namespace {

using checks::BoxesOverlap;
using checks::SegmentDistance;

constexpr int kScenesPerCheck = 12;

scene::RawScene Generate(Domain domain, int64_t index, uint64_t seed = 1) {
  SyntheticOptions options;
  options.domain = domain;
  options.seed = seed;
  absl::StatusOr<scene::RawScene> scene = GenerateScene(options, index);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.ok() ? *std::move(scene) : scene::RawScene{};
}

SceneWithTruth GenerateWithTruth(Domain domain, int64_t index) {
  SyntheticOptions options;
  options.domain = domain;
  absl::StatusOr<SceneWithTruth> scene = GenerateSceneWithTruth(options, index);
  EXPECT_TRUE(scene.ok()) << scene.status();
  return scene.ok() ? *std::move(scene) : SceneWithTruth{};
}

int ValidCount(const scene::RawTrack& track) {
  int count = 0;
  for (const scene::RawState& s : track.states) count += s.valid ? 1 : 0;
  return count;
}

bool IsVehicle(scene::AgentType type) {
  return type == scene::AgentType::kVehicle || type == scene::AgentType::kBus ||
         type == scene::AgentType::kMotorcyclist;
}

class SceneGeneratorDomainTest : public ::testing::TestWithParam<Domain> {};

TEST_P(SceneGeneratorDomainTest, SameInputsSameSceneOtherIndexOtherScene) {
  const scene::RawScene a = Generate(GetParam(), 5);
  const scene::RawScene b = Generate(GetParam(), 5);
  checks::ExpectScenesNear(a, b, 0.0);
  const scene::RawScene c = Generate(GetParam(), 6);
  const scene::RawScene d = Generate(GetParam(), 5, /*seed=*/2);
  EXPECT_NE(a.scenario_id, c.scenario_id);
  EXPECT_NE(a.scenario_id, d.scenario_id);
  ASSERT_FALSE(a.tracks.empty());
  ASSERT_FALSE(c.tracks.empty());
  EXPECT_NE(a.tracks[a.ego_track_index].states[0].x, c.tracks[c.ego_track_index].states[0].x);
}

TEST_P(SceneGeneratorDomainTest, ScenesAreValidWithEgoObservedEverywhere) {
  const bool a2 = GetParam() == Domain::kA2;
  for (int i = 0; i < kScenesPerCheck; ++i) {
    const scene::RawScene scene = Generate(GetParam(), i);
    SCOPED_TRACE(scene.scenario_id);
    EXPECT_TRUE(scene::ValidateRawScene(scene).ok());
    EXPECT_EQ(scene.timestamps_seconds.size(), a2 ? 110u : 91u);
    EXPECT_EQ(scene.current_step, a2 ? 49 : 10);
    EXPECT_EQ(scene.dataset, a2 ? scene::DatasetId::kArgoverse2 : scene::DatasetId::kWaymo);
    for (size_t k = 1; k < scene.timestamps_seconds.size(); ++k) {
      EXPECT_NEAR(scene.timestamps_seconds[k] - scene.timestamps_seconds[k - 1], 0.1, 1e-6);
    }
    ASSERT_GE(scene.ego_track_index, 0);
    const scene::RawTrack& ego = scene.tracks[scene.ego_track_index];
    EXPECT_EQ(ValidCount(ego), static_cast<int>(scene.timestamps_seconds.size()));
    std::set<std::string> ids;
    for (const scene::RawTrack& track : scene.tracks) {
      EXPECT_GT(ValidCount(track), 0) << track.native_id;
      ids.insert(track.native_id);
      for (const scene::RawState& s : track.states) {
        if (s.valid) continue;
        EXPECT_EQ(s.x, 0.0);
        EXPECT_EQ(s.y, 0.0);
        EXPECT_EQ(s.z, 0.0);
        EXPECT_EQ(s.heading, 0.0);
        EXPECT_EQ(s.length, 0.0);
      }
    }
    EXPECT_EQ(ids.size(), scene.tracks.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Domains, SceneGeneratorDomainTest,
                         ::testing::Values(Domain::kA2, Domain::kWo),
                         [](const ::testing::TestParamInfo<Domain>& info) {
                           return DomainName(info.param);
                         });

TEST(SceneGeneratorTest, A2ScenesLookLikeArgoverse2) {
  for (int i = 0; i < kScenesPerCheck; ++i) {
    const scene::RawScene scene = Generate(Domain::kA2, i);
    SCOPED_TRACE(scene.scenario_id);
    EXPECT_EQ(scene.scenario_id.size(), 36u);
    EXPECT_FALSE(scene.map_name.empty());
    EXPECT_TRUE(scene.a2.map_id.has_value());
    EXPECT_GE(scene.tracks.size(), 20u);
    EXPECT_LE(scene.tracks.size(), 90u);
    const scene::RawTrack& ego = scene.tracks[scene.ego_track_index];
    EXPECT_EQ(ego.native_id, "AV");
    EXPECT_EQ(ego.numeric_id, -1);
    EXPECT_EQ(ego.a2_category, scene::A2TrackCategory::kUnscoredTrack);
    ASSERT_GE(scene.focal_track_index, 0);
    const scene::RawTrack& focal = scene.tracks[scene.focal_track_index];
    EXPECT_EQ(focal.a2_category, scene::A2TrackCategory::kFocalTrack);
    EXPECT_EQ(ValidCount(focal), 110);
    const double moved = std::hypot(focal.states[109].x - focal.states[0].x,
                                    focal.states[109].y - focal.states[0].y);
    EXPECT_GT(moved, 1.0);
    int focal_count = 0;
    for (const scene::RawTrack& track : scene.tracks) {
      ASSERT_TRUE(track.a2_category.has_value());
      focal_count += *track.a2_category == scene::A2TrackCategory::kFocalTrack ? 1 : 0;
      if (*track.a2_category == scene::A2TrackCategory::kScoredTrack) {
        EXPECT_EQ(ValidCount(track), 110);
      }
      if (&track != &ego) {
        EXPECT_EQ(track.numeric_id, std::stoll(track.native_id));
      }
      for (const scene::RawState& s : track.states) {
        EXPECT_EQ(s.z, 0.0);
        EXPECT_EQ(s.length, 0.0);
        EXPECT_EQ(s.width, 0.0);
      }
    }
    EXPECT_EQ(focal_count, 1);
    EXPECT_TRUE(scene.tracks_to_predict.empty());
    EXPECT_TRUE(scene.dynamic_map_states.empty());
    // A2 map: lanes with stored centerlines (z = 0, spacing <= 2 m) and boundaries, no WO features.
    EXPECT_FALSE(scene.map.lanes.empty());
    EXPECT_FALSE(scene.map.drivable_areas.empty());
    EXPECT_TRUE(scene.map.road_edges.empty());
    EXPECT_TRUE(scene.map.road_lines.empty());
    EXPECT_TRUE(scene.map.stop_signs.empty());
    for (const scene::RawLane& lane : scene.map.lanes) {
      EXPECT_EQ(lane.centerline_source, scene::CenterlineSource::kStored);
      EXPECT_FALSE(lane.left_boundary.empty());
      EXPECT_FALSE(lane.right_boundary.empty());
      for (size_t p = 0; p < lane.centerline.size(); ++p) {
        EXPECT_EQ(lane.centerline[p].z(), 0.0);
        if (p > 0) {
          EXPECT_LE((lane.centerline[p] - lane.centerline[p - 1]).norm(), 2.0);
        }
      }
    }
    for (const scene::RawPolygon& crosswalk : scene.map.crosswalks) {
      EXPECT_EQ(crosswalk.polygon.size(), 4u);
    }
  }
}

TEST(SceneGeneratorTest, WoScenesLookLikeWaymo) {
  for (int i = 0; i < kScenesPerCheck; ++i) {
    const scene::RawScene scene = Generate(Domain::kWo, i);
    SCOPED_TRACE(scene.scenario_id);
    EXPECT_EQ(scene.scenario_id.size(), 16u);
    EXPECT_GE(scene.tracks.size(), 40u);
    EXPECT_LE(scene.tracks.size(), 140u);
    EXPECT_EQ(scene.focal_track_index, -1);
    ASSERT_FALSE(scene.tracks_to_predict.empty());
    EXPECT_LE(scene.tracks_to_predict.size(), 8u);
    std::set<int> targets;
    for (const scene::RawRequiredPrediction& target : scene.tracks_to_predict) {
      targets.insert(target.track_index);
      EXPECT_TRUE(scene.tracks[target.track_index].states[10].valid);
      EXPECT_NE(target.difficulty, scene::WoDifficulty::kNone);
    }
    EXPECT_EQ(targets.size(), scene.tracks_to_predict.size());
    for (const scene::RawTrack& track : scene.tracks) {
      EXPECT_FALSE(track.a2_category.has_value());
      EXPECT_EQ(track.native_type.rfind("TYPE_", 0), 0u) << track.native_type;
      for (const scene::RawState& s : track.states) {
        if (!s.valid) continue;
        EXPECT_GT(s.length, 0.0);
        EXPECT_GT(s.width, 0.0);
        EXPECT_GT(s.height, 0.0);
        EXPECT_EQ(s.heading, static_cast<double>(static_cast<float>(s.heading)));
      }
    }
    EXPECT_EQ(scene.dynamic_map_states.size(), 91u);
    EXPECT_FALSE(scene.map.road_edges.empty());
    EXPECT_FALSE(scene.map.road_lines.empty());
    EXPECT_TRUE(scene.map.drivable_areas.empty());
    for (const scene::RawLane& lane : scene.map.lanes) {
      ASSERT_TRUE(lane.speed_limit.has_value());
      for (size_t p = 1; p < lane.centerline.size(); ++p) {
        EXPECT_LE((lane.centerline[p] - lane.centerline[p - 1]).head<2>().norm(), 0.5 + 1e-9);
      }
    }
  }
}

TEST(SceneGeneratorTest, WoTargetWindowIsCompleteInMostScenesButNotAll) {
  // The marginal task needs a non-sdc target valid at native step 49 and the 40 steps after.
  const int scenes = 60;
  int complete = 0;
  for (int i = 0; i < scenes; ++i) {
    const scene::RawScene scene = Generate(Domain::kWo, i);
    bool found = false;
    for (const scene::RawRequiredPrediction& target : scene.tracks_to_predict) {
      if (target.track_index == scene.ego_track_index) continue;
      bool all = true;
      for (int k = 49; k <= 89; ++k) all = all && scene.tracks[target.track_index].states[k].valid;
      found = found || all;
    }
    complete += found ? 1 : 0;
  }
  EXPECT_GE(complete, scenes * 6 / 10);
  EXPECT_LT(complete, scenes);
}

TEST(SceneGeneratorTest, NoObservationBeyondTheSensingRange) {
  for (Domain domain : {Domain::kA2, Domain::kWo}) {
    const double range = GetDomainConfig(domain).sensing_range;
    for (int i = 0; i < kScenesPerCheck; ++i) {
      const SceneWithTruth generated = GenerateWithTruth(domain, i);
      const scene::RawScene& scene = generated.scene;
      for (size_t t = 0; t < scene.tracks.size(); ++t) {
        if (static_cast<int>(t) == scene.ego_track_index) continue;
        for (size_t k = 0; k < scene.tracks[t].states.size(); ++k) {
          const scene::RawState& s = scene.tracks[t].states[k];
          if (!s.valid) continue;
          const scene::RawState& ego = scene.tracks[scene.ego_track_index].states[k];
          // 1 m margin for the observation noise of both positions.
          ASSERT_LE(std::hypot(s.x - ego.x, s.y - ego.y), range + 1.0)
              << DomainName(domain) << " scene " << i << " track " << t << " step " << k;
        }
      }
    }
  }
}

TEST(SceneGeneratorTest, MovingVehiclesStayNearLaneCenterlines) {
  for (Domain domain : {Domain::kA2, Domain::kWo}) {
    int checked = 0;
    for (int i = 0; i < 6; ++i) {
      const scene::RawScene scene = Generate(domain, i);
      for (const scene::RawTrack& track : scene.tracks) {
        if (!IsVehicle(track.type)) continue;
        for (size_t k = 0; k < track.states.size(); ++k) {
          const scene::RawState& s = track.states[k];
          if (!s.valid || std::hypot(s.vx, s.vy) < 2.0) continue;
          const Eigen::Vector2d p(s.x, s.y);
          double best = std::numeric_limits<double>::infinity();
          bool off_map_end = false;
          for (const scene::RawLane& lane : scene.map.lanes) {
            for (size_t q = 1; q < lane.centerline.size(); ++q) {
              bool beyond = false;
              const double d = SegmentDistance(p, lane.centerline[q - 1].head<2>(),
                                               lane.centerline[q].head<2>(), &beyond);
              if (d < best) {
                best = d;
                off_map_end = beyond && q + 1 == lane.centerline.size() && lane.successors.empty();
              }
            }
          }
          if (off_map_end) continue;  // driven past the end of the mapped road
          ++checked;
          ASSERT_LE(best, 0.8) << DomainName(domain) << " scene " << i << " track "
                               << track.native_id << " step " << k;
        }
      }
    }
    EXPECT_GT(checked, 500) << DomainName(domain);
  }
}

TEST(SceneGeneratorTest, VehicleBoxesDoNotOverlapAtTheCurrentStep) {
  for (Domain domain : {Domain::kA2, Domain::kWo}) {
    for (int i = 0; i < 20; ++i) {
      const SceneWithTruth generated = GenerateWithTruth(domain, i);
      const scene::RawScene& scene = generated.scene;
      const int k = scene.current_step;
      for (size_t a = 0; a < scene.tracks.size(); ++a) {
        for (size_t b = a + 1; b < scene.tracks.size(); ++b) {
          if (!IsVehicle(scene.tracks[a].type) || !IsVehicle(scene.tracks[b].type)) continue;
          const scene::RawState& sa = generated.truth[a][k];
          const scene::RawState& sb = generated.truth[b][k];
          if (!sa.valid || !sb.valid) continue;
          EXPECT_FALSE(BoxesOverlap({sa.x, sa.y}, sa.heading, sa.length, sa.width, {sb.x, sb.y},
                                    sb.heading, sb.length, sb.width))
              << DomainName(domain) << " scene " << i << " tracks " << scene.tracks[a].native_id
              << " and " << scene.tracks[b].native_id;
        }
      }
    }
  }
}

TEST(SceneGeneratorTest, BadArgumentsAreErrors) {
  SyntheticOptions options;
  EXPECT_EQ(GenerateScene(options, -1).status().code(), absl::StatusCode::kInvalidArgument);
  options.noise = DefaultNoise(Domain::kA2);
  options.noise->non_ego.b1 = -1.0;
  const absl::StatusOr<scene::RawScene> scene = GenerateScene(options, 0);
  ASSERT_FALSE(scene.ok());
  EXPECT_NE(scene.status().message().find("non_ego.b1"), std::string::npos);
  options.noise = DefaultNoise(Domain::kA2);
  options.noise->ego.sigma_diag = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(GenerateScene(options, 0).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace trajbench::synthetic
