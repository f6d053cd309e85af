// Scores the real WO sample scenario against a submission that repeats the ground truth of every
// track to predict: every error is 0 up to the float32 rounding of the submission (about 2.4e-4 m
// at |x| ~ 4000 m), nothing is missed, and each object is the single true positive of its bucket,
// so every AP is 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "datasets/waymo/scenario_file.h"
#include "server/metrics/waymo_motion/motion_metrics_accumulator.h"
#include "server/metrics/waymo_motion/motion_scenario_score.h"

namespace trajbench::metrics {
namespace {

constexpr char kScenarioFile[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";

bool StartsWith(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

TEST(RealScenarioTest, GroundTruthSubmissionScoresPerfectly) {
  if (!std::filesystem::exists(kScenarioFile)) {
    GTEST_SKIP() << "skipped: real WO scenario " << kScenarioFile << " is absent";
  }
  absl::StatusOr<std::vector<scene::RawScene>> scenes = waymo::ReadWoScenarioFile(kScenarioFile);
  ASSERT_TRUE(scenes.ok()) << scenes.status();
  ASSERT_EQ(scenes->size(), 1u);
  const scene::RawScene& truth = scenes->front();
  const MotionMetricsConfig config;

  waymo::MotionScenarioPredictions predictions;
  predictions.scenario_id = truth.scenario_id;
  for (const scene::RawRequiredPrediction& required : truth.tracks_to_predict) {
    const scene::RawTrack& track = truth.tracks[required.track_index];
    waymo::MotionScoredTrajectory trajectory;
    trajectory.confidence = 1.0f;
    for (int i = 0; i < config.PredictionPoints(); ++i) {
      const scene::RawState& state = track.states[config.TrackStepOfPoint(i)];
      trajectory.x.push_back(static_cast<float>(state.x));
      trajectory.y.push_back(static_cast<float>(state.y));
    }
    predictions.objects.push_back({static_cast<int32_t>(track.numeric_id), {trajectory}});
  }

  absl::StatusOr<MotionScenarioScore> score = ScoreMotionScenario(truth, predictions, config);
  ASSERT_TRUE(score.ok()) << score.status();
  // waymo.md: tracks_to_predict = track indices 72, 43, 42.
  ASSERT_EQ(score->objects.size(), 3u);
  EXPECT_EQ(score->objects[0].track_index, 72);
  EXPECT_EQ(score->objects[1].track_index, 43);
  EXPECT_EQ(score->objects[2].track_index, 42);

  absl::StatusOr<MotionMetricsAccumulator> accumulator = MotionMetricsAccumulator::Create(config);
  ASSERT_TRUE(accumulator.ok());
  ASSERT_TRUE(accumulator->Add(*score).ok());
  const std::map<std::string, double> values = accumulator->Values();
  for (const char* key : {"waymo.minADE", "waymo.minFDE", "waymo.miss_rate", "waymo.mAP",
                          "waymo.soft_mAP", "waymo.minADE@3s", "waymo.mAP@8s"}) {
    EXPECT_TRUE(values.contains(key)) << key;
  }
  for (const auto& [key, value] : values) {
    if (StartsWith(key, "waymo.minADE") || StartsWith(key, "waymo.minFDE")) {
      EXPECT_LT(value, 1e-3) << key;
    } else if (StartsWith(key, "waymo.miss_rate")) {
      EXPECT_EQ(value, 0.0) << key;
    } else if (StartsWith(key, "waymo.mAP") || StartsWith(key, "waymo.soft_mAP")) {
      EXPECT_EQ(value, 1.0) << key;
    }
  }
}

}  // namespace
}  // namespace trajbench::metrics
