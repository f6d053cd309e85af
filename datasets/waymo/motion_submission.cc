#include "datasets/waymo/motion_submission.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/bounded_file.h"
#include "datasets/waymo/submission_metadata.h"
#include "datasets/waymo/wire_enum.h"
#include "waymo/motion_submission.pb.h"

namespace trajbench::waymo {
namespace {

std::string ObjectName(const MotionScenarioPredictions& scenario, int32_t object_id) {
  return absl::StrCat("motion scenario '", scenario.scenario_id, "' object ", object_id);
}

absl::Status ValidateObject(const MotionScenarioPredictions& scenario,
                            const MotionObjectPrediction& object) {
  if (object.trajectories.empty() ||
      object.trajectories.size() > static_cast<size_t>(kMotionMaxTrajectories)) {
    return absl::InvalidArgumentError(
        absl::StrCat(ObjectName(scenario, object.object_id), ": ", object.trajectories.size(),
                     " trajectories, expected 1 to ", kMotionMaxTrajectories));
  }
  for (size_t k = 0; k < object.trajectories.size(); ++k) {
    const MotionScoredTrajectory& trajectory = object.trajectories[k];
    if (trajectory.x.size() != static_cast<size_t>(kMotionPoints) ||
        trajectory.y.size() != static_cast<size_t>(kMotionPoints)) {
      return absl::InvalidArgumentError(absl::StrCat(
          ObjectName(scenario, object.object_id), " trajectory ", k, ": ", trajectory.x.size(),
          " center_x and ", trajectory.y.size(), " center_y points, expected ", kMotionPoints));
    }
    if (!std::isfinite(trajectory.confidence)) {
      return absl::InvalidArgumentError(absl::StrCat(
          ObjectName(scenario, object.object_id), " trajectory ", k, ": confidence is not finite"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<MotionSubmission> ParseMotionSubmission(std::string_view bytes,
                                                       const std::string& source) {
  MotionChallengeSubmission proto;
  if (bytes.size() > kMaxSubmissionFileBytes ||
      !proto.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return absl::DataLossError(absl::StrCat(source, ": ", bytes.size(),
                                            " bytes do not parse as a MotionChallengeSubmission"));
  }
  MotionSubmission out;
  out.scenarios.reserve(proto.scenario_predictions_size());
  for (int i = 0; i < proto.scenario_predictions_size(); ++i) {
    const ChallengeScenarioPredictions& predictions = proto.scenario_predictions(i);
    if (predictions.has_joint_prediction()) {
      return absl::UnimplementedError(absl::StrCat(source, ": scenario_predictions[", i,
                                                   "] (scenario '", predictions.scenario_id(),
                                                   "') holds a joint prediction"));
    }
    MotionScenarioPredictions& scenario = out.scenarios.emplace_back();
    scenario.scenario_id = predictions.scenario_id();
    for (const SingleObjectPrediction& prediction :
         predictions.single_predictions().predictions()) {
      MotionObjectPrediction& object = scenario.objects.emplace_back();
      object.object_id = prediction.object_id();
      for (const ScoredTrajectory& scored : prediction.trajectories()) {
        const Trajectory& trajectory = scored.trajectory();
        object.trajectories.push_back(
            {scored.confidence(),
             std::vector<float>(trajectory.center_x().begin(), trajectory.center_x().end()),
             std::vector<float>(trajectory.center_y().begin(), trajectory.center_y().end())});
      }
    }
  }
  out.submission_type = WireEnumValue(proto, MotionChallengeSubmission::kSubmissionTypeFieldNumber,
                                      proto.has_submission_type(), proto.submission_type());
  out.metadata = SubmissionMetadataFromProto(proto);
  return out;
}

absl::StatusOr<MotionSubmission> ReadMotionSubmission(const std::string& path, uint64_t max_bytes) {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string bytes,
                             ReadBoundedFile(path, std::min(max_bytes, kMaxSubmissionFileBytes)));
  return ParseMotionSubmission(bytes, path);
}

std::string EncodeMotionSubmission(const MotionSubmission& submission) {
  MotionChallengeSubmission proto;
  for (const MotionScenarioPredictions& scenario : submission.scenarios) {
    ChallengeScenarioPredictions* predictions = proto.add_scenario_predictions();
    predictions->set_scenario_id(scenario.scenario_id);
    PredictionSet* set = predictions->mutable_single_predictions();
    for (const MotionObjectPrediction& object : scenario.objects) {
      SingleObjectPrediction* prediction = set->add_predictions();
      prediction->set_object_id(object.object_id);
      for (const MotionScoredTrajectory& trajectory : object.trajectories) {
        ScoredTrajectory* scored = prediction->add_trajectories();
        scored->set_confidence(trajectory.confidence);
        Trajectory* points = scored->mutable_trajectory();
        points->mutable_center_x()->Add(trajectory.x.begin(), trajectory.x.end());
        points->mutable_center_y()->Add(trajectory.y.begin(), trajectory.y.end());
      }
    }
  }
  SetWireEnumValue(
      &proto, MotionChallengeSubmission::kSubmissionTypeFieldNumber, submission.submission_type,
      MotionChallengeSubmission::SubmissionType_IsValid, [&proto](int32_t v) {
        proto.set_submission_type(static_cast<MotionChallengeSubmission::SubmissionType>(v));
      });
  SetSubmissionMetadata(submission.metadata, proto);
  return proto.SerializeAsString();
}

absl::Status ValidateMotionSubmission(const MotionSubmission& submission) {
  std::set<std::string> scenario_ids;
  for (size_t i = 0; i < submission.scenarios.size(); ++i) {
    const MotionScenarioPredictions& scenario = submission.scenarios[i];
    if (scenario.scenario_id.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("motion scenario_predictions[", i, "] has no scenario_id"));
    }
    if (!scenario_ids.insert(scenario.scenario_id).second) {
      return absl::InvalidArgumentError(
          absl::StrCat("motion scenario '", scenario.scenario_id, "' appears more than once"));
    }
    std::set<int32_t> object_ids;
    for (const MotionObjectPrediction& object : scenario.objects) {
      if (!object_ids.insert(object.object_id).second) {
        return absl::InvalidArgumentError(
            absl::StrCat(ObjectName(scenario, object.object_id), ": predicted more than once"));
      }
      TRAJBENCH_RETURN_IF_ERROR(ValidateObject(scenario, object));
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::waymo
