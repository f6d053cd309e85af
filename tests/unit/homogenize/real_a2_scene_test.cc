#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/homogenize/homogenizer.h"
#include "datasets/poly/bernstein_curve.h"
#include "datasets/scene/scene.h"

namespace trajbench::homogenize {
namespace {

constexpr char kScenarioDir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";

class RealA2SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::is_directory(kScenarioDir)) {
      GTEST_SKIP() << "A2 scenario directory " << kScenarioDir << " is absent";
    }
    absl::StatusOr<scene::RawScene> raw = argoverse2::ReadA2ScenarioDir(kScenarioDir);
    ASSERT_TRUE(raw.ok()) << raw.status();
    raw_ = *std::move(raw);
  }

  HomogenizeOutcome HomogenizeValid(Task task) {
    HomogenizeOptions options;
    options.task = task;
    absl::StatusOr<HomogenizeOutcome> outcome = Homogenize(raw_, options);
    EXPECT_TRUE(outcome.ok()) << outcome.status();
    if (!outcome.ok()) return {};
    if (outcome->scene.has_value()) {
      const absl::Status valid = scene::ValidateScene(*outcome->scene);
      EXPECT_TRUE(valid.ok()) << valid;
    }
    return *std::move(outcome);
  }

  scene::RawScene raw_;
};

TEST_F(RealA2SceneTest, MarginalTargetIsTheFocalTrack) {
  const HomogenizeOutcome outcome = HomogenizeValid(Task::kMarginal);
  ASSERT_TRUE(outcome.scene.has_value()) << outcome.drop_reason;
  const scene::Scene& scene = *outcome.scene;
  EXPECT_EQ(scene.input.current_step, 49);
  EXPECT_EQ(scene.input.num_history_steps, 50);
  EXPECT_EQ(scene.truth.num_future_steps, 60);
  EXPECT_NEAR(scene.input.dt, 0.1, 1e-3);
  ASSERT_EQ(scene.input.target_agents.size(), 1u);
  const int target = scene.input.target_agents[0];
  const scene::RawTrack& focal = raw_.tracks[raw_.focal_track_index];
  EXPECT_EQ(scene.input.agents[target].native_id, focal.native_id);
  ASSERT_GE(outcome.ego_agent, 0);
  EXPECT_EQ(scene.input.agents[outcome.ego_agent].native_id, "AV");
  // History row 49 and future row 0 are the focal track's native steps 49 and 50.
  EXPECT_EQ(scene.input.agents[target].positions(49, 0), focal.states[49].x);
  EXPECT_EQ(scene.truth.agents[target].positions(0, 1), focal.states[50].y);
  // The tracked history ends near the current observation.
  const scene::BernsteinPiece& piece = scene.input.agents[target].history_curve;
  const poly::BernsteinCurve curve(piece.control_points, piece.s0, piece.s1);
  EXPECT_LT((curve.Position(0.0) - Eigen::Vector2d(focal.states[49].x, focal.states[49].y)).norm(),
            0.5);
}

TEST_F(RealA2SceneTest, JointTargetsAreTheScoredTracksValidAtStep49) {
  int expected = 0;
  for (const scene::RawTrack& track : raw_.tracks) {
    const bool scored = track.a2_category == scene::A2TrackCategory::kScoredTrack ||
                        track.a2_category == scene::A2TrackCategory::kFocalTrack;
    if (scored && track.states[49].valid) ++expected;
  }
  const HomogenizeOutcome outcome = HomogenizeValid(Task::kJoint);
  ASSERT_TRUE(outcome.scene.has_value()) << outcome.drop_reason;
  EXPECT_EQ(static_cast<int>(outcome.scene->input.target_agents.size()), expected);
  EXPECT_EQ(outcome.scene->truth.evaluated_agents, outcome.scene->input.target_agents);
}

TEST_F(RealA2SceneTest, MapIsSplitIntoProtocolAndEvaluationParts) {
  const HomogenizeOutcome outcome = HomogenizeValid(Task::kMarginal);
  ASSERT_TRUE(outcome.scene.has_value()) << outcome.drop_reason;
  int lanes = 0;
  for (const scene::RawLane& lane : raw_.map.lanes) {
    if (scene::IsLane(lane.type) && !lane.centerline.empty()) ++lanes;
  }
  const size_t crosswalks = raw_.map.crosswalks.size();
  EXPECT_EQ(outcome.scene->input.map.size(), lanes + 2 * crosswalks);
  const scene::EvaluationMap& map = outcome.scene->truth.map;
  EXPECT_EQ(map.drivable_area_boundaries.size(), raw_.map.drivable_areas.size());
  EXPECT_FALSE(map.road_edges.empty());
  EXPECT_TRUE(map.traffic_lights.empty());
}

}  // namespace
}  // namespace trajbench::homogenize
