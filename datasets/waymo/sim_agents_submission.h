// WO Sim Agents challenge submissions: one raw (unframed) serialized SimAgentsChallengeSubmission
// per file, as plain structs.
//
// Coordinates stay float32, as in the proto and the Sim Agents metric definitions (waymo.md 4).
// Only x, y, z and heading of a SimulatedTrajectory are kept (the optional box sizes, type and
// validity are dropped). ParseSimAgentsSubmission fails with DataLoss naming `source` when the
// bytes do not parse; it does not validate. ReadSimAgentsSubmission reads at most `max_bytes`
// (see bounded_file.h) and parses. EncodeSimAgentsSubmission is the inverse of the parse for every
// kept field (for tests and tools).
//
// ValidateSimAgentsSubmission checks the challenge rules of waymo.md 3 for every scenario: a
// non-empty scenario_id, exactly kSimAgentsJointScenes joint scenes, in each of them every
// trajectory holds exactly kSimAgentsSteps values of x, y, z and heading, object ids are unique
// within a joint scene and every joint scene has the object ids of joint scene 0. Messages name the
// scenario, the joint scene and the object (InvalidArgument). ValidateSimAgentsRollouts adds the
// check against the logged scene: the object ids are exactly the ids of the tracks valid at its
// current step (the first missing or extra id is named).
#ifndef TRAJBENCH_DATASETS_WAYMO_SIM_AGENTS_SUBMISSION_H_
#define TRAJBENCH_DATASETS_WAYMO_SIM_AGENTS_SUBMISSION_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/waymo/submission_metadata.h"

namespace trajbench::waymo {

inline constexpr int kSimAgentsJointScenes = 32;
inline constexpr int kSimAgentsSteps = 80;
// protobuf cannot parse a message of 2 GiB or more.
inline constexpr uint64_t kMaxSubmissionFileBytes = (uint64_t{1} << 31) - 1;

struct SimAgentsTrajectory {
  int32_t object_id = 0;
  std::vector<float> x;
  std::vector<float> y;
  std::vector<float> z;
  std::vector<float> heading;
};

struct SimAgentsJointScene {
  std::vector<SimAgentsTrajectory> trajectories;
};

struct SimAgentsScenarioRollouts {
  std::string scenario_id;
  std::vector<SimAgentsJointScene> joint_scenes;
};

// SimAgentsChallengeSubmission: the rollouts and the metadata fields.
struct SimAgentsSubmission {
  std::vector<SimAgentsScenarioRollouts> scenario_rollouts;
  int32_t submission_type = 0;  // wire value: 0 UNKNOWN, 1 SIM_AGENTS_SUBMISSION
  SubmissionMetadata metadata;
  bool acknowledge_complies_with_closed_loop_requirement = false;
};

absl::StatusOr<SimAgentsSubmission> ParseSimAgentsSubmission(std::string_view bytes,
                                                             const std::string& source);

absl::StatusOr<SimAgentsSubmission> ReadSimAgentsSubmission(
    const std::string& path, uint64_t max_bytes = kMaxSubmissionFileBytes);

std::string EncodeSimAgentsSubmission(const SimAgentsSubmission& submission);

absl::Status ValidateSimAgentsSubmission(const SimAgentsSubmission& submission);

absl::Status ValidateSimAgentsRollouts(const SimAgentsScenarioRollouts& rollouts,
                                       const scene::RawScene& scene);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SIM_AGENTS_SUBMISSION_H_
