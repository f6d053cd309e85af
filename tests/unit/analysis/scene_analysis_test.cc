#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "datasets/analysis/task_complexity.h"
#include "datasets/analysis/trajectory_extraction.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::analysis {
namespace {

constexpr int kSteps = 110;
constexpr double kDt = 0.1;

// A track moving on x(t) = x0 + v t at y0, valid on [first_valid, last_valid].
scene::RawTrack StraightTrack(const std::string& id, scene::AgentType type, double x0, double y0,
                              double speed, int first_valid = 0, int last_valid = kSteps - 1) {
  scene::RawTrack track;
  track.native_id = id;
  track.type = type;
  track.states.resize(kSteps);
  for (int t = first_valid; t <= last_valid; ++t) {
    scene::RawState& s = track.states[t];
    s.valid = true;
    s.x = x0 + speed * kDt * t;
    s.y = y0;
    s.vx = speed;
    s.heading = 0.0;
  }
  return track;
}

scene::RawScene BaseScene() {
  scene::RawScene raw;
  raw.dataset = scene::DatasetId::kArgoverse2;
  raw.scenario_id = "hand-made";
  raw.current_step = 49;
  for (int t = 0; t < kSteps; ++t) raw.timestamps_seconds.push_back(kDt * t);
  raw.tracks.push_back(StraightTrack("AV", scene::AgentType::kVehicle, 0.0, 0.0, 8.0));
  raw.ego_track_index = 0;
  return raw;
}

TEST(TrajectoryExtraction, CountsEachReasonOnce) {
  scene::RawScene raw = BaseScene();
  // Kept: a moving vehicle 10 m to the side.
  raw.tracks.push_back(StraightTrack("moving", scene::AgentType::kVehicle, 0.0, 10.0, 5.0));
  // Static: 0.02 m/s over 5 s is 0.1 m <= 0.5 m.
  raw.tracks.push_back(StraightTrack("parked", scene::AgentType::kVehicle, 5.0, -8.0, 0.02));
  // Too short: 40 valid steps < 51 samples of a 5-s segment.
  raw.tracks.push_back(StraightTrack("short", scene::AgentType::kVehicle, 0.0, 20.0, 5.0, 0, 39));
  // Out of view: valid 0..59 (segments start at 0..9), step 30 invalid, always inside.
  scene::RawTrack gap = StraightTrack("gap", scene::AgentType::kVehicle, 0.0, 30.0, 5.0, 0, 59);
  gap.states[30].valid = false;
  raw.tracks.push_back(gap);
  // RTS deviation: a 6 m lateral jump at every step from 55 on inside each segment (valid 0..60).
  scene::RawTrack jump = StraightTrack("jump", scene::AgentType::kVehicle, 0.0, -20.0, 5.0, 0, 60);
  for (int t = 30; t <= 60; ++t) jump.states[t].y += (t % 2 == 0 ? 6.0 : -6.0);
  raw.tracks.push_back(jump);
  // Another class: not counted for vehicles.
  raw.tracks.push_back(StraightTrack("walker", scene::AgentType::kPedestrian, 0.0, 5.0, 1.2));

  ExtractionOptions options;
  options.analysis_class = AnalysisClass::kVehicle;
  options.duration = 5.0;
  Extraction extraction;
  ASSERT_TRUE(ExtractTrajectories(raw, options, extraction).ok());
  const ExtractionCounts& c = extraction.counts;
  EXPECT_EQ(c.tracks, 5);
  EXPECT_EQ(c.too_short, 1);
  EXPECT_EQ(c.candidates, 4);
  EXPECT_EQ(c.out_of_view, 1);
  EXPECT_EQ(c.static_tracks, 1);
  EXPECT_EQ(c.rts_deviation + c.rts_acceleration, 1);
  EXPECT_EQ(c.kept, 1);
  ASSERT_EQ(extraction.trajectories.size(), 1u);
  // 5 s at 10 Hz: 51 samples spanning exactly 5 s, with the ego pose at each.
  const AnalysisTrajectory& kept = extraction.trajectories.front();
  ASSERT_EQ(kept.times.size(), 51u);
  EXPECT_NEAR(kept.times.back() - kept.times.front(), 5.0, 1e-9);
  EXPECT_EQ(kept.ego_positions.size(), 51u);

  // The same seed picks the same segment; the ego class sees the one ego track.
  Extraction again;
  ASSERT_TRUE(ExtractTrajectories(raw, options, again).ok());
  EXPECT_EQ(again.trajectories.front().times.front(), kept.times.front());
  options.analysis_class = AnalysisClass::kEgo;
  Extraction ego;
  ASSERT_TRUE(ExtractTrajectories(raw, options, ego).ok());
  EXPECT_EQ(ego.counts.kept, 1);
  EXPECT_TRUE(ego.trajectories.front().ego_positions.empty());
}

// Alternating +-3 cm in both axes, as a noisy detector would jitter: each step moves
// |(0.06, 0.06)| = 0.085 m, so the summed path of 50 steps is 4.2 m whatever the motion.
void AddJitter(scene::RawTrack& track) {
  for (int t = 0; t < kSteps; ++t) {
    const double sign = t % 2 == 0 ? 1.0 : -1.0;
    track.states[t].x += 0.03 * sign;
    track.states[t].y += 0.03 * sign;
  }
}

TEST(TrajectoryExtraction, StaticIsStartToEndDisplacementNotNoisyPathLength) {
  scene::RawScene raw = BaseScene();
  // Parked with jitter: a 50-step segment starts and ends on the same jitter sign, so its
  // displacement is 0 <= 0.5 m (static); its summed path is 4.2 m (not static by path length).
  scene::RawTrack parked = StraightTrack("parked", scene::AgentType::kVehicle, 5.0, -8.0, 0.0);
  AddJitter(parked);
  raw.tracks.push_back(parked);
  // A walker covering 0.6 m in 5 s (0.12 m/s) with the same jitter: displacement 0.6 m > 0.5 m.
  scene::RawTrack walker = StraightTrack("walker", scene::AgentType::kPedestrian, 0.0, 5.0, 0.12);
  AddJitter(walker);
  raw.tracks.push_back(walker);
  // A walker covering 0.4 m: static.
  scene::RawTrack slow = StraightTrack("slow", scene::AgentType::kPedestrian, 0.0, 9.0, 0.08);
  AddJitter(slow);
  raw.tracks.push_back(slow);

  ExtractionOptions options;
  options.duration = 5.0;
  options.analysis_class = AnalysisClass::kVehicle;
  Extraction vehicles;
  ASSERT_TRUE(ExtractTrajectories(raw, options, vehicles).ok());
  EXPECT_EQ(vehicles.counts.static_tracks, 1);
  EXPECT_EQ(vehicles.counts.kept, 0);
  options.analysis_class = AnalysisClass::kPedestrian;
  Extraction pedestrians;
  ASSERT_TRUE(ExtractTrajectories(raw, options, pedestrians).ok());
  EXPECT_EQ(pedestrians.counts.static_tracks, 1);
  EXPECT_EQ(pedestrians.counts.kept, 1);
  ASSERT_EQ(pedestrians.trajectories.size(), 1u);
  const AnalysisTrajectory& kept = pedestrians.trajectories.front();
  EXPECT_NEAR((kept.positions.back() - kept.positions.front()).norm(), 0.6, 1e-9);
}

TEST(TaskComplexity, ConstantVelocityIsOneZeroAndEasy) {
  scene::RawScene raw = BaseScene();
  scene::RawTrack target = StraightTrack("target", scene::AgentType::kVehicle, 0.0, 5.0, 10.0);
  target.a2_category = scene::A2TrackCategory::kFocalTrack;
  raw.tracks.push_back(target);
  // A second target that moves 2 m to its left over the 4.1-s horizon at 10 m/s:
  // d = (41 m, 2 m) / (10 m/s * 4.1 s) = (1, 2 / 41).
  scene::RawTrack drifting = StraightTrack("drift", scene::AgentType::kVehicle, 0.0, -5.0, 10.0);
  drifting.a2_category = scene::A2TrackCategory::kScoredTrack;
  for (int t = 50; t < kSteps; ++t) drifting.states[t].y += 2.0 * std::min(1.0, (t - 49) / 41.0);
  raw.tracks.push_back(drifting);
  // Kalman difficulty at t0 + 6 s (step 109; t0 = step 49): a target at 12 m/s that stops at t0
  // is forecast 12 m/s * 6 s = 72 m too far (hard, >= 60 m); one that slows from 10 to 4 m/s at
  // t0 is 6 m/s * 6 s = 36 m off (medium, in [30, 60) m).
  scene::RawTrack stopping = StraightTrack("stop", scene::AgentType::kVehicle, 0.0, 15.0, 12.0);
  stopping.a2_category = scene::A2TrackCategory::kScoredTrack;
  for (int t = 50; t < kSteps; ++t) stopping.states[t].x = stopping.states[49].x;
  raw.tracks.push_back(stopping);
  scene::RawTrack slowing = StraightTrack("slow-down", scene::AgentType::kVehicle, 0.0, 25.0, 10.0);
  slowing.a2_category = scene::A2TrackCategory::kScoredTrack;
  for (int t = 50; t < kSteps; ++t) {
    slowing.states[t].x = slowing.states[49].x + 4.0 * kDt * (t - 49);
  }
  raw.tracks.push_back(slowing);
  // Observed 4.1 s ahead (step 90) but not 6 s ahead: unrated.
  scene::RawTrack leaving =
      StraightTrack("leave", scene::AgentType::kVehicle, 0.0, 35.0, 10.0, 0, 95);
  leaving.a2_category = scene::A2TrackCategory::kScoredTrack;
  raw.tracks.push_back(leaving);
  // A slow scored agent is skipped.
  scene::RawTrack slow = StraightTrack("slow", scene::AgentType::kPedestrian, 0.0, 9.0, 0.5);
  slow.a2_category = scene::A2TrackCategory::kScoredTrack;
  raw.tracks.push_back(slow);

  ComplexitySummary summary;
  ASSERT_TRUE(AddTaskComplexity(raw, ComplexityOptions{}, summary).ok());
  ASSERT_EQ(summary.agents.size(), 5u);
  EXPECT_EQ(summary.skipped_slow, 1);
  EXPECT_NEAR(summary.agents[0].normalized_deviation.x(), 1.0, 1e-9);
  EXPECT_NEAR(summary.agents[0].normalized_deviation.y(), 0.0, 1e-9);
  // The noise-free constant-velocity history is forecast exactly (the filter's velocity
  // converges to 10 m/s over 50 samples): error well below the 2 m easy threshold.
  EXPECT_LT(summary.agents[0].kalman_error, 0.05);
  EXPECT_EQ(summary.agents[0].difficulty, Difficulty::kEasy);
  EXPECT_NEAR(summary.agents[1].normalized_deviation.x(), 1.0, 1e-9);
  EXPECT_NEAR(summary.agents[1].normalized_deviation.y(), 2.0 / 41.0, 1e-9);
  // Its forecast misses the 2 m drift (reached at 4.1 s, kept to 6 s): about 2 m, easy.
  EXPECT_NEAR(summary.agents[1].kalman_error, 2.0, 0.05);
  EXPECT_EQ(summary.agents[1].difficulty, Difficulty::kEasy);
  EXPECT_NEAR(summary.agents[2].kalman_error, 72.0, 0.5);
  EXPECT_EQ(summary.agents[2].difficulty, Difficulty::kHard);
  EXPECT_NEAR(summary.agents[3].kalman_error, 36.0, 0.5);
  EXPECT_EQ(summary.agents[3].difficulty, Difficulty::kMedium);
  EXPECT_EQ(summary.agents[4].difficulty, Difficulty::kUnrated);
  EXPECT_EQ(summary.agents[4].kalman_error, -1.0);
}

}  // namespace
}  // namespace trajbench::analysis
