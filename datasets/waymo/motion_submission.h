// WO motion prediction challenge submissions: one raw (unframed) serialized
// MotionChallengeSubmission, as plain structs. Only single-object predictions (the motion
// prediction task) are read; a scenario carrying a joint prediction (interaction task) is
// Unimplemented.
//
// Points stay float32, as in the proto. A trajectory holds kMotionPoints points: track steps
// current + 5, current + 10, ..., current + 80 (2 Hz from 0.5 s; steps 15, 20, ..., 90 in WO).
// ParseMotionSubmission fails with DataLoss naming `source` when the bytes do not parse;
// ReadMotionSubmission reads at most `max_bytes` (see bounded_file.h) and parses;
// EncodeMotionSubmission is the inverse for every kept field.
//
// ValidateMotionSubmission checks, with messages naming the scenario and the object
// (InvalidArgument): every scenario has a non-empty scenario_id that no other scenario has; object
// ids are unique within a scenario; every object has 1 to kMotionMaxTrajectories scored
// trajectories, each with exactly kMotionPoints values of x and y and a finite confidence.
#ifndef TRAJBENCH_DATASETS_WAYMO_MOTION_SUBMISSION_H_
#define TRAJBENCH_DATASETS_WAYMO_MOTION_SUBMISSION_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/waymo/sim_agents_submission.h"
#include "datasets/waymo/submission_metadata.h"

namespace trajbench::waymo {

inline constexpr int kMotionPoints = 16;
inline constexpr int kMotionMaxTrajectories = 6;

struct MotionScoredTrajectory {
  float confidence = 0.0f;
  std::vector<float> x;
  std::vector<float> y;
};

struct MotionObjectPrediction {
  int32_t object_id = 0;
  std::vector<MotionScoredTrajectory> trajectories;
};

struct MotionScenarioPredictions {
  std::string scenario_id;
  std::vector<MotionObjectPrediction> objects;
};

// MotionChallengeSubmission: the predictions and the metadata fields.
struct MotionSubmission {
  std::vector<MotionScenarioPredictions> scenarios;
  // Wire value: 0 UNKNOWN, 1 MOTION_PREDICTION, 2 INTERACTION_PREDICTION.
  int32_t submission_type = 0;
  SubmissionMetadata metadata;
};

absl::StatusOr<MotionSubmission> ParseMotionSubmission(std::string_view bytes,
                                                       const std::string& source);

absl::StatusOr<MotionSubmission> ReadMotionSubmission(const std::string& path,
                                                      uint64_t max_bytes = kMaxSubmissionFileBytes);

std::string EncodeMotionSubmission(const MotionSubmission& submission);

absl::Status ValidateMotionSubmission(const MotionSubmission& submission);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_MOTION_SUBMISSION_H_
