#include "datasets/waymo/sim_agents_submission.h"

#include <algorithm>
#include <optional>
#include <set>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/bounded_file.h"
#include "datasets/waymo/submission_metadata.h"
#include "datasets/waymo/wire_enum.h"
#include "waymo/sim_agents_submission.pb.h"

namespace trajbench::waymo {
namespace {

std::vector<float> Floats(const google::protobuf::RepeatedField<float>& values) {
  return std::vector<float>(values.begin(), values.end());
}

std::string JointSceneName(const SimAgentsScenarioRollouts& rollouts, size_t joint_scene) {
  return absl::StrCat("sim agents scenario '", rollouts.scenario_id, "' joint scene ", joint_scene);
}

absl::Status CheckSteps(const SimAgentsScenarioRollouts& rollouts, size_t joint_scene,
                        const SimAgentsTrajectory& trajectory) {
  const std::pair<const char*, size_t> lengths[] = {{"center_x", trajectory.x.size()},
                                                    {"center_y", trajectory.y.size()},
                                                    {"center_z", trajectory.z.size()},
                                                    {"heading", trajectory.heading.size()}};
  for (const auto& [field, length] : lengths) {
    if (length != static_cast<size_t>(kSimAgentsSteps)) {
      return absl::InvalidArgumentError(
          absl::StrCat(JointSceneName(rollouts, joint_scene), " object ", trajectory.object_id,
                       ": ", field, " has ", length, " steps, expected ", kSimAgentsSteps));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<std::set<int32_t>> UniqueObjectIds(const SimAgentsScenarioRollouts& rollouts,
                                                  size_t joint_scene) {
  std::set<int32_t> ids;
  for (const SimAgentsTrajectory& trajectory : rollouts.joint_scenes[joint_scene].trajectories) {
    if (!ids.insert(trajectory.object_id).second) {
      return absl::InvalidArgumentError(absl::StrCat(JointSceneName(rollouts, joint_scene),
                                                     " object ", trajectory.object_id,
                                                     ": simulated more than once"));
    }
  }
  return ids;
}

// The first id of `a` that is not in `b`.
std::optional<int32_t> FirstMissing(const std::set<int32_t>& a, const std::set<int32_t>& b) {
  for (const int32_t id : a) {
    if (!b.contains(id)) return id;
  }
  return std::nullopt;
}

absl::Status ValidateScenario(const SimAgentsScenarioRollouts& rollouts, size_t index) {
  if (rollouts.scenario_id.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("sim agents scenario_rollouts[", index, "] has no scenario_id"));
  }
  if (rollouts.joint_scenes.size() != static_cast<size_t>(kSimAgentsJointScenes)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sim agents scenario '", rollouts.scenario_id, "' has ", rollouts.joint_scenes.size(),
        " joint scenes, expected ", kSimAgentsJointScenes));
  }
  std::set<int32_t> first_ids;
  for (size_t j = 0; j < rollouts.joint_scenes.size(); ++j) {
    for (const SimAgentsTrajectory& trajectory : rollouts.joint_scenes[j].trajectories) {
      TRAJBENCH_RETURN_IF_ERROR(CheckSteps(rollouts, j, trajectory));
    }
    TRAJBENCH_ASSIGN_OR_RETURN(std::set<int32_t> ids, UniqueObjectIds(rollouts, j));
    if (j == 0) {
      first_ids = std::move(ids);
      continue;
    }
    if (const std::optional<int32_t> extra = FirstMissing(ids, first_ids)) {
      return absl::InvalidArgumentError(absl::StrCat(JointSceneName(rollouts, j), " object ",
                                                     *extra, ": absent from joint scene 0"));
    }
    if (const std::optional<int32_t> missing = FirstMissing(first_ids, ids)) {
      return absl::InvalidArgumentError(absl::StrCat(JointSceneName(rollouts, j), " object ",
                                                     *missing,
                                                     ": missing (present in joint "
                                                     "scene 0)"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<SimAgentsSubmission> ParseSimAgentsSubmission(std::string_view bytes,
                                                             const std::string& source) {
  SimAgentsChallengeSubmission proto;
  if (bytes.size() > kMaxSubmissionFileBytes ||
      !proto.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return absl::DataLossError(absl::StrCat(
        source, ": ", bytes.size(), " bytes do not parse as a SimAgentsChallengeSubmission"));
  }
  SimAgentsSubmission out;
  out.scenario_rollouts.reserve(proto.scenario_rollouts_size());
  for (const ScenarioRollouts& rollouts : proto.scenario_rollouts()) {
    SimAgentsScenarioRollouts& scenario = out.scenario_rollouts.emplace_back();
    scenario.scenario_id = rollouts.scenario_id();
    scenario.joint_scenes.reserve(rollouts.joint_scenes_size());
    for (const JointScene& joint : rollouts.joint_scenes()) {
      SimAgentsJointScene& joint_scene = scenario.joint_scenes.emplace_back();
      joint_scene.trajectories.reserve(joint.simulated_trajectories_size());
      for (const SimulatedTrajectory& trajectory : joint.simulated_trajectories()) {
        joint_scene.trajectories.push_back(
            {trajectory.object_id(), Floats(trajectory.center_x()), Floats(trajectory.center_y()),
             Floats(trajectory.center_z()), Floats(trajectory.heading())});
      }
    }
  }
  out.submission_type =
      WireEnumValue(proto, SimAgentsChallengeSubmission::kSubmissionTypeFieldNumber,
                    proto.has_submission_type(), proto.submission_type());
  out.metadata = SubmissionMetadataFromProto(proto);
  out.acknowledge_complies_with_closed_loop_requirement =
      proto.acknowledge_complies_with_closed_loop_requirement();
  return out;
}

absl::StatusOr<SimAgentsSubmission> ReadSimAgentsSubmission(const std::string& path,
                                                            uint64_t max_bytes) {
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string bytes,
                             ReadBoundedFile(path, std::min(max_bytes, kMaxSubmissionFileBytes)));
  return ParseSimAgentsSubmission(bytes, path);
}

std::string EncodeSimAgentsSubmission(const SimAgentsSubmission& submission) {
  SimAgentsChallengeSubmission proto;
  for (const SimAgentsScenarioRollouts& scenario : submission.scenario_rollouts) {
    ScenarioRollouts* rollouts = proto.add_scenario_rollouts();
    rollouts->set_scenario_id(scenario.scenario_id);
    for (const SimAgentsJointScene& joint_scene : scenario.joint_scenes) {
      JointScene* joint = rollouts->add_joint_scenes();
      for (const SimAgentsTrajectory& trajectory : joint_scene.trajectories) {
        SimulatedTrajectory* out = joint->add_simulated_trajectories();
        out->set_object_id(trajectory.object_id);
        out->mutable_center_x()->Add(trajectory.x.begin(), trajectory.x.end());
        out->mutable_center_y()->Add(trajectory.y.begin(), trajectory.y.end());
        out->mutable_center_z()->Add(trajectory.z.begin(), trajectory.z.end());
        out->mutable_heading()->Add(trajectory.heading.begin(), trajectory.heading.end());
      }
    }
  }
  SetWireEnumValue(
      &proto, SimAgentsChallengeSubmission::kSubmissionTypeFieldNumber, submission.submission_type,
      SimAgentsChallengeSubmission::SubmissionType_IsValid, [&proto](int32_t v) {
        proto.set_submission_type(static_cast<SimAgentsChallengeSubmission::SubmissionType>(v));
      });
  SetSubmissionMetadata(submission.metadata, proto);
  proto.set_acknowledge_complies_with_closed_loop_requirement(
      submission.acknowledge_complies_with_closed_loop_requirement);
  return proto.SerializeAsString();
}

absl::Status ValidateSimAgentsSubmission(const SimAgentsSubmission& submission) {
  for (size_t i = 0; i < submission.scenario_rollouts.size(); ++i) {
    TRAJBENCH_RETURN_IF_ERROR(ValidateScenario(submission.scenario_rollouts[i], i));
  }
  return absl::OkStatus();
}

absl::Status ValidateSimAgentsRollouts(const SimAgentsScenarioRollouts& rollouts,
                                       const scene::RawScene& scene) {
  if (rollouts.scenario_id != scene.scenario_id) {
    return absl::InvalidArgumentError(absl::StrCat("sim agents scenario '", rollouts.scenario_id,
                                                   "' checked against scene '", scene.scenario_id,
                                                   "'"));
  }
  std::set<int32_t> expected;
  for (const scene::RawTrack& track : scene.tracks) {
    const size_t step = static_cast<size_t>(scene.current_step);
    if (step < track.states.size() && track.states[step].valid) {
      expected.insert(static_cast<int32_t>(track.numeric_id));
    }
  }
  for (size_t j = 0; j < rollouts.joint_scenes.size(); ++j) {
    TRAJBENCH_ASSIGN_OR_RETURN(const std::set<int32_t> ids, UniqueObjectIds(rollouts, j));
    if (const std::optional<int32_t> extra = FirstMissing(ids, expected)) {
      return absl::InvalidArgumentError(
          absl::StrCat(JointSceneName(rollouts, j), " object ", *extra,
                       ": not a track valid at the current step ", scene.current_step));
    }
    if (const std::optional<int32_t> missing = FirstMissing(expected, ids)) {
      return absl::InvalidArgumentError(absl::StrCat(JointSceneName(rollouts, j), " object ",
                                                     *missing, ": valid at the current step ",
                                                     scene.current_step, " but not simulated"));
    }
  }
  return absl::OkStatus();
}

}  // namespace trajbench::waymo
