#include "datasets/homogenize/target_selection.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/unit/homogenize/raw_scene_builder.h"

namespace trajbench::homogenize {
namespace {

using builder::AddTrackToPredict;
using builder::AddVehicle;
using builder::Invalidate;
using builder::MakeScene;
using ::testing::ElementsAre;
using ::testing::IsEmpty;

const StepWindow kWaymoWindow{50, 49, 41, 0.1};
const StepWindow kArgoverseWindow{50, 49, 60, 0.1};

// A WO scene of five vehicles: 0 the ego, 1 invalid at future step 70, 2 and 3 fully observed,
// 4 invalid at the new current step 49; tracks_to_predict = 0, 1, 4, 2, 3.
scene::RawScene WaymoScene() {
  scene::RawScene raw = MakeScene(scene::DatasetId::kWaymo);
  for (int id = 0; id < 5; ++id) AddVehicle(&raw, 100 + id, {10.0 * id, 0}, {5, 0});
  raw.ego_track_index = 0;
  Invalidate(&raw, 1, 70);
  Invalidate(&raw, 4, 49);
  for (int track : {0, 1, 4, 2, 3}) AddTrackToPredict(&raw, track);
  return raw;
}

TEST(TargetSelectionTest, ArgoverseMarginalTargetIsTheFocalTrack) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2);
  for (int id = 0; id < 3; ++id) AddVehicle(&raw, id, {10.0 * id, 0}, {5, 0});
  raw.tracks[0].a2_category = scene::A2TrackCategory::kScoredTrack;
  raw.tracks[2].a2_category = scene::A2TrackCategory::kFocalTrack;
  raw.focal_track_index = 2;
  DecisionCounts decisions;
  const TargetChoice choice = ChooseTargets(raw, Task::kMarginal, kArgoverseWindow, &decisions);
  EXPECT_THAT(choice.tracks, ElementsAre(2));
  EXPECT_TRUE(choice.drop_reason.empty());
}

TEST(TargetSelectionTest, WaymoMarginalSkipsEgoAndPartlyObservedAgents) {
  const scene::RawScene raw = WaymoScene();
  DecisionCounts decisions;
  const TargetChoice choice = ChooseTargets(raw, Task::kMarginal, kWaymoWindow, &decisions);
  // 0 is the ego, 1 misses step 70, 4 misses step 49: the first fully observed one is 2.
  EXPECT_THAT(choice.tracks, ElementsAre(2));
  EXPECT_EQ(decisions["target.skipped_ego"], 1);
  EXPECT_EQ(decisions["target.skipped_not_fully_observed"], 2);
}

TEST(TargetSelectionTest, WaymoMarginalOnlyLooksAtTheHorizon) {
  scene::RawScene raw = WaymoScene();
  // With a horizon of 20 steps (native 50..69), step 70 does not count: 1 becomes the target.
  DecisionCounts decisions;
  const TargetChoice choice =
      ChooseTargets(raw, Task::kMarginal, StepWindow{50, 49, 20, 0.1}, &decisions);
  EXPECT_THAT(choice.tracks, ElementsAre(1));
}

TEST(TargetSelectionTest, WaymoMarginalWithoutCandidateIsDropped) {
  scene::RawScene raw = WaymoScene();
  raw.tracks_to_predict.clear();
  for (int track : {0, 1, 4}) AddTrackToPredict(&raw, track);
  DecisionCounts decisions;
  const TargetChoice choice = ChooseTargets(raw, Task::kMarginal, kWaymoWindow, &decisions);
  EXPECT_THAT(choice.tracks, IsEmpty());
  EXPECT_EQ(choice.drop_reason, "no_valid_marginal_target");
}

TEST(TargetSelectionTest, JointTakesEveryAnnotatedTargetValidAtTheCurrentStep) {
  const scene::RawScene raw = WaymoScene();
  DecisionCounts decisions;
  const TargetChoice joint = ChooseTargets(raw, Task::kJoint, kWaymoWindow, &decisions);
  // The ego and the agent missing a future step stay; 4 (invalid at 49) does not.
  EXPECT_THAT(joint.tracks, ElementsAre(0, 1, 2, 3));
  EXPECT_EQ(decisions["target.skipped_invalid_at_current"], 1);
  const TargetChoice sim = ChooseTargets(raw, Task::kSimAgents, kWaymoWindow, &decisions);
  EXPECT_THAT(sim.tracks, ElementsAre(0, 1, 2, 3));
}

TEST(TargetSelectionTest, ArgoverseJointTakesScoredAndFocalTracks) {
  scene::RawScene raw = MakeScene(scene::DatasetId::kArgoverse2);
  for (int id = 0; id < 4; ++id) AddVehicle(&raw, id, {10.0 * id, 0}, {5, 0});
  raw.tracks[0].a2_category = scene::A2TrackCategory::kUnscoredTrack;
  raw.tracks[1].a2_category = scene::A2TrackCategory::kScoredTrack;
  raw.tracks[2].a2_category = scene::A2TrackCategory::kFocalTrack;
  raw.tracks[3].a2_category = scene::A2TrackCategory::kTrackFragment;
  raw.focal_track_index = 2;
  DecisionCounts decisions;
  EXPECT_THAT(ChooseTargets(raw, Task::kJoint, kArgoverseWindow, &decisions).tracks,
              ElementsAre(1, 2));
}

TEST(TargetSelectionTest, SceneWithoutJointTargetIsDroppedPerTask) {
  scene::RawScene raw = WaymoScene();
  raw.tracks_to_predict.clear();
  AddTrackToPredict(&raw, 4);
  DecisionCounts decisions;
  EXPECT_EQ(ChooseTargets(raw, Task::kJoint, kWaymoWindow, &decisions).drop_reason,
            "no_valid_joint_target");
  EXPECT_EQ(ChooseTargets(raw, Task::kSimAgents, kWaymoWindow, &decisions).drop_reason,
            "no_valid_sim_agents_target");
}

}  // namespace
}  // namespace trajbench::homogenize
