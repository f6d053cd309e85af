// MotionMetricsAccumulator: pools MotionScenarioScores over scenarios into the WO motion
// challenge values; mergeable so that threads can accumulate separately.
//
// Grouping: by object type (track AgentType: "vehicle", "pedestrian", "cyclist"; every other type
// goes to "other") and measurement step (its label, e.g. "3s"). Within a group, as the reference
// does: minADE, minFDE, miss rate and overlap rate are means over the objects where the value is
// present; AP per trajectory bucket pools the samples and ground truth counts of all objects, and
// mAP (soft mAP) is the mean AP over the buckets that hold samples.
//
// Values() keys (a value with no data is absent, never 0):
//   waymo.<metric>@<step>.<type>   the group value;
//   waymo.<metric>@<step>          the mean over vehicle / pedestrian / cyclist groups present
//                                  (the challenge reports each object type and ranks by the
//                                  mean over types; "other" is reported but not in the mean);
//   waymo.<metric>                 the mean of the @<step> values over the steps (the
//                                  leaderboard's headline, a mean over horizons);
//   waymo.<metric>.<type>          the mean of the type's @<step> values over the steps;
// with <metric> in minADE, minFDE, miss_rate, overlap_rate, mAP, soft_mAP.
//
// Create fails on an invalid config. Add fails (InvalidArgument naming the scenario) when an
// object's step count differs from the config's measurement steps. Merge fails when the other
// accumulator has different measurement step labels.
//
// The per-scene part (without mAP) is in motion_scene_metrics.h.
#ifndef TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_ACCUMULATOR_H_
#define TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_ACCUMULATOR_H_

#include <array>
#include <map>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "server/metrics/waymo_motion/average_precision.h"
#include "server/metrics/waymo_motion/motion_metrics_config.h"
#include "server/metrics/waymo_motion/motion_scenario_score.h"
#include "server/metrics/waymo_motion/trajectory_type.h"

namespace trajbench::metrics {

class MotionMetricsAccumulator {
 public:
  static absl::StatusOr<MotionMetricsAccumulator> Create(const MotionMetricsConfig& config);

  absl::Status Add(const MotionScenarioScore& score);
  absl::Status Merge(const MotionMetricsAccumulator& other);

  std::map<std::string, double> Values() const;

  int num_scenarios() const { return num_scenarios_; }

 private:
  struct MeanStat {
    double sum = 0.0;
    int count = 0;
    void Add(double value) {
      sum += value;
      ++count;
    }
  };
  struct BucketSamples {
    std::vector<ApSample> samples;
    std::vector<ApSample> soft_samples;
    int num_ground_truth = 0;
  };
  struct GroupStats {
    MeanStat min_ade;
    MeanStat min_fde;
    MeanStat miss;
    MeanStat overlap;
    std::array<BucketSamples, kNumTrajectoryTypes> buckets;
    void Merge(const GroupStats& other);
  };

  explicit MotionMetricsAccumulator(std::vector<std::string> step_labels)
      : step_labels_(std::move(step_labels)) {}

  // One group per (type name, step index).
  std::vector<std::string> step_labels_;
  std::map<std::string, std::vector<GroupStats>> groups_;
  int num_scenarios_ = 0;
};

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_WAYMO_MOTION_MOTION_METRICS_ACCUMULATOR_H_
