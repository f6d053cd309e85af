#include "datasets/scene/raw_scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace trajbench::scene {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

RawTrack Track(std::string id, std::optional<A2TrackCategory> category, int num_steps) {
  RawTrack track;
  track.native_id = std::move(id);
  track.a2_category = category;
  track.states.resize(num_steps);
  for (RawState& state : track.states) state.valid = true;
  return track;
}

// Three steps, current step 1; tracks: AV (unscored), 12 (fragment), 11 (scored), 10 (focal).
RawScene A2Scene() {
  RawScene scene;
  scene.dataset = DatasetId::kArgoverse2;
  scene.scenario_id = "s1";
  scene.map_name = "austin";
  scene.timestamps_seconds = {0.0, 0.1, 0.2};
  scene.current_step = 1;
  scene.tracks.push_back(Track("AV", A2TrackCategory::kUnscoredTrack, 3));
  scene.tracks.push_back(Track("12", A2TrackCategory::kTrackFragment, 3));
  scene.tracks.push_back(Track("11", A2TrackCategory::kScoredTrack, 3));
  scene.tracks.push_back(Track("10", A2TrackCategory::kFocalTrack, 3));
  scene.ego_track_index = 0;
  scene.focal_track_index = 3;
  return scene;
}

RawScene WoScene() {
  RawScene scene;
  scene.dataset = DatasetId::kWaymo;
  scene.scenario_id = "w1";
  scene.timestamps_seconds = {0.0, 0.1, 0.2};
  scene.current_step = 1;
  for (const char* id : {"5", "6", "7"}) scene.tracks.push_back(Track(id, std::nullopt, 3));
  scene.ego_track_index = 1;
  scene.tracks_to_predict = {{2, WoDifficulty::kLevel1}, {0, WoDifficulty::kLevel2}};
  scene.dynamic_map_states.resize(3);
  return scene;
}

// Numbering from reference/waymo.md section 2 and reference/argoverse2.md section 1.
TEST(RawSceneTest, NativeEnumNumbering) {
  EXPECT_EQ(static_cast<int32_t>(A2TrackCategory::kTrackFragment), 0);
  EXPECT_EQ(static_cast<int32_t>(A2TrackCategory::kUnscoredTrack), 1);
  EXPECT_EQ(static_cast<int32_t>(A2TrackCategory::kScoredTrack), 2);
  EXPECT_EQ(static_cast<int32_t>(A2TrackCategory::kFocalTrack), 3);
  EXPECT_EQ(static_cast<int32_t>(WoDifficulty::kLevel1), 1);
  EXPECT_EQ(static_cast<int32_t>(WoDifficulty::kLevel2), 2);
  EXPECT_EQ(static_cast<int32_t>(WoLaneType::kFreeway), 1);
  EXPECT_EQ(static_cast<int32_t>(WoLaneType::kSurfaceStreet), 2);
  EXPECT_EQ(static_cast<int32_t>(WoLaneType::kBikeLane), 3);
  EXPECT_EQ(static_cast<int32_t>(WoRoadLineType::kBrokenSingleWhite), 1);
  EXPECT_EQ(static_cast<int32_t>(WoRoadLineType::kSolidDoubleYellow), 7);
  EXPECT_EQ(static_cast<int32_t>(WoRoadLineType::kPassingDoubleYellow), 8);
  EXPECT_EQ(static_cast<int32_t>(WoRoadEdgeType::kBoundary), 1);
  EXPECT_EQ(static_cast<int32_t>(WoRoadEdgeType::kMedian), 2);
}

TEST(RawSceneTest, UnlistedWireValuesSurvive) {
  RawLane lane;
  lane.wo_type = static_cast<WoLaneType>(17);
  EXPECT_EQ(static_cast<int32_t>(lane.wo_type), 17);
}

TEST(RawSceneTest, MilesPerHourConversion) {
  // 1 mile = 1609.344 m, 1 h = 3600 s.
  EXPECT_DOUBLE_EQ(kMetersPerSecondPerMph, 1609.344 / 3600.0);
}

TEST(RawSceneTest, A2ScoredTracksAreScoredAndFocalInTrackOrder) {
  EXPECT_THAT(ScoredTrackIndices(A2Scene()), ElementsAre(2, 3));
}

TEST(RawSceneTest, WoScoredTracksFollowTracksToPredictOrder) {
  EXPECT_THAT(ScoredTrackIndices(WoScene()), ElementsAre(2, 0));
}

TEST(RawSceneTest, NoScoredTracks) {
  RawScene scene = A2Scene();
  for (RawTrack& track : scene.tracks) track.a2_category = A2TrackCategory::kTrackFragment;
  EXPECT_THAT(ScoredTrackIndices(scene), IsEmpty());
}

TEST(RawSceneTest, ValidScenesPass) {
  EXPECT_TRUE(ValidateRawScene(A2Scene()).ok());
  EXPECT_TRUE(ValidateRawScene(WoScene()).ok());
}

TEST(RawSceneTest, InvalidStatesMayHoldAnything) {
  RawScene scene = WoScene();
  scene.tracks[0].states[2] = RawState{};
  scene.tracks[0].states[2].x = std::nan("");
  EXPECT_TRUE(ValidateRawScene(scene).ok());
}

void ExpectInvalid(const RawScene& scene, const std::string& fragment) {
  const absl::Status status = ValidateRawScene(scene);
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << fragment;
  EXPECT_THAT(status.message(),
              AllOf(HasSubstr("scenario '" + scene.scenario_id + "'"), HasSubstr(fragment)));
}

TEST(RawSceneTest, RejectsMissingTimestamps) {
  RawScene scene = A2Scene();
  scene.timestamps_seconds.clear();
  ExpectInvalid(scene, "no timestamps");
}

TEST(RawSceneTest, RejectsNonIncreasingTimestamps) {
  RawScene scene = A2Scene();
  scene.timestamps_seconds = {0.0, 0.2, 0.2};
  ExpectInvalid(scene, "not strictly increasing at step 2");
}

TEST(RawSceneTest, RejectsNonFiniteTimestamp) {
  RawScene scene = A2Scene();
  scene.timestamps_seconds[1] = std::nan("");
  ExpectInvalid(scene, "timestamp of step 1");
}

TEST(RawSceneTest, RejectsCurrentStepOutOfRange) {
  RawScene scene = A2Scene();
  scene.current_step = 3;
  ExpectInvalid(scene, "current_step 3");
  scene.current_step = -1;
  ExpectInvalid(scene, "current_step -1");
}

TEST(RawSceneTest, RejectsTrackWithWrongStateCount) {
  RawScene scene = A2Scene();
  scene.tracks[2].states.pop_back();
  ExpectInvalid(scene, "track 2 (id '11') has 2 states, expected 3");
}

TEST(RawSceneTest, RejectsRepeatedNativeId) {
  RawScene scene = A2Scene();
  scene.tracks[1].native_id = "AV";
  ExpectInvalid(scene, "track 1 repeats the id 'AV'");
}

TEST(RawSceneTest, RejectsNonFiniteValueInValidState) {
  RawScene scene = A2Scene();
  scene.tracks[3].states[1].vy = std::numeric_limits<double>::infinity();
  ExpectInvalid(scene, "track 3 (id '10') step 1: valid state with non-finite vy");
}

TEST(RawSceneTest, RejectsTrackIndicesOutOfRange) {
  RawScene ego = A2Scene();
  ego.ego_track_index = 4;
  ExpectInvalid(ego, "ego_track_index 4");
  RawScene focal = A2Scene();
  focal.focal_track_index = -2;
  ExpectInvalid(focal, "focal_track_index -2");
  RawScene required = WoScene();
  required.tracks_to_predict[1].track_index = 3;
  ExpectInvalid(required, "tracks_to_predict[1].track_index 3");
}

TEST(RawSceneTest, RejectsDynamicMapStatesOfWrongLength) {
  RawScene scene = WoScene();
  scene.dynamic_map_states.resize(2);
  ExpectInvalid(scene, "2 dynamic map states, expected 0 or 3");
}

}  // namespace
}  // namespace trajbench::scene
