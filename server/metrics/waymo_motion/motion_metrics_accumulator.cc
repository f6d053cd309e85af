#include "server/metrics/waymo_motion/motion_metrics_accumulator.h"

#include <optional>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::metrics {
namespace {

constexpr std::array<const char*, 6> kMetricNames = {"minADE",       "minFDE", "miss_rate",
                                                     "overlap_rate", "mAP",    "soft_mAP"};
constexpr std::array<const char*, 3> kChallengeTypes = {"vehicle", "pedestrian", "cyclist"};

std::string BreakdownTypeName(scene::AgentType type) {
  switch (type) {
    case scene::AgentType::kVehicle:
      return "vehicle";
    case scene::AgentType::kPedestrian:
      return "pedestrian";
    case scene::AgentType::kCyclist:
      return "cyclist";
    default:
      return "other";
  }
}

// Mean of the present values; nullopt when none is.
class OptionalMean {
 public:
  void Add(std::optional<double> value) {
    if (value.has_value()) {
      sum_ += *value;
      ++count_;
    }
  }
  std::optional<double> Get() const {
    if (count_ == 0) {
      return std::nullopt;
    }
    return sum_ / count_;
  }

 private:
  double sum_ = 0.0;
  int count_ = 0;
};

}  // namespace

void MotionMetricsAccumulator::GroupStats::Merge(const GroupStats& other) {
  min_ade.sum += other.min_ade.sum;
  min_ade.count += other.min_ade.count;
  min_fde.sum += other.min_fde.sum;
  min_fde.count += other.min_fde.count;
  miss.sum += other.miss.sum;
  miss.count += other.miss.count;
  overlap.sum += other.overlap.sum;
  overlap.count += other.overlap.count;
  for (int b = 0; b < kNumTrajectoryTypes; ++b) {
    buckets[b].samples.insert(buckets[b].samples.end(), other.buckets[b].samples.begin(),
                              other.buckets[b].samples.end());
    buckets[b].soft_samples.insert(buckets[b].soft_samples.end(),
                                   other.buckets[b].soft_samples.begin(),
                                   other.buckets[b].soft_samples.end());
    buckets[b].num_ground_truth += other.buckets[b].num_ground_truth;
  }
}

absl::StatusOr<MotionMetricsAccumulator> MotionMetricsAccumulator::Create(
    const MotionMetricsConfig& config) {
  TRAJBENCH_RETURN_IF_ERROR(ValidateMotionMetricsConfig(config));
  std::vector<std::string> labels;
  for (const MotionMeasurementStep& step : config.measurement_steps) {
    labels.push_back(step.label);
  }
  return MotionMetricsAccumulator(std::move(labels));
}

absl::Status MotionMetricsAccumulator::Add(const MotionScenarioScore& score) {
  for (const MotionObjectScore& object : score.objects) {
    if (object.steps.size() != step_labels_.size()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "scenario '", score.scenario_id, "' object ", object.object_id, ": ", object.steps.size(),
          " measurement steps, the accumulator has ", step_labels_.size()));
    }
  }
  for (const MotionObjectScore& object : score.objects) {
    std::vector<GroupStats>& groups = groups_[BreakdownTypeName(object.agent_type)];
    groups.resize(step_labels_.size());
    for (size_t s = 0; s < step_labels_.size(); ++s) {
      const MotionStepScore& step = object.steps[s];
      GroupStats& group = groups[s];
      if (step.min_ade.has_value()) {
        group.min_ade.Add(*step.min_ade);
      }
      if (step.min_fde.has_value()) {
        group.min_fde.Add(*step.min_fde);
      }
      if (step.miss.has_value()) {
        group.miss.Add(*step.miss ? 1.0 : 0.0);
      }
      group.overlap.Add(step.overlap ? 1.0 : 0.0);
      if (object.trajectory_type.has_value()) {
        BucketSamples& bucket =
            group.buckets[static_cast<int>(TrajectoryBucket(*object.trajectory_type))];
        bucket.samples.insert(bucket.samples.end(), step.ap_samples.begin(), step.ap_samples.end());
        bucket.soft_samples.insert(bucket.soft_samples.end(), step.soft_ap_samples.begin(),
                                   step.soft_ap_samples.end());
        bucket.num_ground_truth += step.counts_as_ground_truth ? 1 : 0;
      }
    }
  }
  ++num_scenarios_;
  return absl::OkStatus();
}

absl::Status MotionMetricsAccumulator::Merge(const MotionMetricsAccumulator& other) {
  if (other.step_labels_ != step_labels_) {
    return absl::InvalidArgumentError(
        "motion metrics accumulators with different measurement steps cannot be merged");
  }
  for (const auto& [type, other_groups] : other.groups_) {
    std::vector<GroupStats>& groups = groups_[type];
    groups.resize(step_labels_.size());
    for (size_t s = 0; s < step_labels_.size(); ++s) {
      groups[s].Merge(other_groups[s]);
    }
  }
  num_scenarios_ += other.num_scenarios_;
  return absl::OkStatus();
}

std::map<std::string, double> MotionMetricsAccumulator::Values() const {
  // values[metric][step][type]
  std::map<std::string, std::map<std::string, std::map<std::string, double>>> values;
  for (const auto& [type, groups] : groups_) {
    for (size_t s = 0; s < step_labels_.size(); ++s) {
      const GroupStats& group = groups[s];
      const std::string& step = step_labels_[s];
      const auto set_mean = [&](const char* metric, const MeanStat& stat) {
        if (stat.count > 0) {
          values[metric][step][type] = stat.sum / stat.count;
        }
      };
      set_mean("minADE", group.min_ade);
      set_mean("minFDE", group.min_fde);
      set_mean("miss_rate", group.miss);
      set_mean("overlap_rate", group.overlap);
      OptionalMean map, soft_map;
      for (const BucketSamples& bucket : group.buckets) {
        if (!bucket.samples.empty()) {
          map.Add(AveragePrecision(bucket.samples, bucket.num_ground_truth));
        }
        if (!bucket.soft_samples.empty()) {
          soft_map.Add(AveragePrecision(bucket.soft_samples, bucket.num_ground_truth));
        }
      }
      if (map.Get().has_value()) {
        values["mAP"][step][type] = *map.Get();
      }
      if (soft_map.Get().has_value()) {
        values["soft_mAP"][step][type] = *soft_map.Get();
      }
    }
  }

  std::map<std::string, double> result;
  for (const char* metric : kMetricNames) {
    const auto metric_values = values.find(metric);
    if (metric_values == values.end()) {
      continue;
    }
    OptionalMean over_steps;
    std::map<std::string, OptionalMean> type_over_steps;
    for (const std::string& step : step_labels_) {
      const auto step_values = metric_values->second.find(step);
      if (step_values == metric_values->second.end()) {
        continue;
      }
      OptionalMean over_types;
      for (const auto& [type, value] : step_values->second) {
        result[absl::StrCat("waymo.", metric, "@", step, ".", type)] = value;
        type_over_steps[type].Add(value);
      }
      for (const char* type : kChallengeTypes) {
        const auto value = step_values->second.find(type);
        if (value != step_values->second.end()) {
          over_types.Add(value->second);
        }
      }
      if (over_types.Get().has_value()) {
        result[absl::StrCat("waymo.", metric, "@", step)] = *over_types.Get();
        over_steps.Add(*over_types.Get());
      }
    }
    if (over_steps.Get().has_value()) {
      result[absl::StrCat("waymo.", metric)] = *over_steps.Get();
    }
    for (const auto& [type, mean] : type_over_steps) {
      result[absl::StrCat("waymo.", metric, ".", type)] = *mean.Get();
    }
  }
  return result;
}

}  // namespace trajbench::metrics
