// The metadata every WO challenge submission carries (fields 3..13 of both
// SimAgentsChallengeSubmission and MotionChallengeSubmission, which number them alike), and its
// copy from and to either generated message.
#ifndef TRAJBENCH_DATASETS_WAYMO_SUBMISSION_METADATA_H_
#define TRAJBENCH_DATASETS_WAYMO_SUBMISSION_METADATA_H_

#include <string>
#include <vector>

namespace trajbench::waymo {

struct SubmissionMetadata {
  std::string account_name;
  std::string unique_method_name;
  std::vector<std::string> authors;
  std::string affiliation;
  std::string description;
  std::string method_link;
  bool uses_lidar_data = false;
  bool uses_camera_data = false;
  bool uses_public_model_pretraining = false;
  std::string num_model_parameters;  // e.g. "200K"
  std::vector<std::string> public_model_names;
};

// `Proto` is SimAgentsChallengeSubmission or MotionChallengeSubmission.
template <typename Proto>
SubmissionMetadata SubmissionMetadataFromProto(const Proto& proto) {
  SubmissionMetadata metadata;
  metadata.account_name = proto.account_name();
  metadata.unique_method_name = proto.unique_method_name();
  metadata.authors.assign(proto.authors().begin(), proto.authors().end());
  metadata.affiliation = proto.affiliation();
  metadata.description = proto.description();
  metadata.method_link = proto.method_link();
  metadata.uses_lidar_data = proto.uses_lidar_data();
  metadata.uses_camera_data = proto.uses_camera_data();
  metadata.uses_public_model_pretraining = proto.uses_public_model_pretraining();
  metadata.num_model_parameters = proto.num_model_parameters();
  metadata.public_model_names.assign(proto.public_model_names().begin(),
                                     proto.public_model_names().end());
  return metadata;
}

template <typename Proto>
void SetSubmissionMetadata(const SubmissionMetadata& metadata, Proto& proto) {
  proto.set_account_name(metadata.account_name);
  proto.set_unique_method_name(metadata.unique_method_name);
  for (const std::string& author : metadata.authors) proto.add_authors(author);
  proto.set_affiliation(metadata.affiliation);
  proto.set_description(metadata.description);
  proto.set_method_link(metadata.method_link);
  proto.set_uses_lidar_data(metadata.uses_lidar_data);
  proto.set_uses_camera_data(metadata.uses_camera_data);
  proto.set_uses_public_model_pretraining(metadata.uses_public_model_pretraining);
  proto.set_num_model_parameters(metadata.num_model_parameters);
  for (const std::string& name : metadata.public_model_names) proto.add_public_model_names(name);
}

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SUBMISSION_METADATA_H_
