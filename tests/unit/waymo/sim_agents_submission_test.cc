#include "datasets/waymo/sim_agents_submission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "datasets/waymo/scenario_file.h"

namespace trajbench::waymo {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr char kSubmissionFile[] = "../shared/data/wo/test_submission.binproto";
constexpr char kScenarioFile[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

void WriteFileBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

SimAgentsTrajectory Trajectory(int32_t object_id, int steps) {
  SimAgentsTrajectory trajectory;
  trajectory.object_id = object_id;
  for (int t = 0; t < steps; ++t) {
    trajectory.x.push_back(static_cast<float>(object_id + t));
    trajectory.y.push_back(0.5f * static_cast<float>(t));
    trajectory.z.push_back(-1.0f);
    trajectory.heading.push_back(0.25f);
  }
  return trajectory;
}

// One scenario "s" of 32 joint scenes with objects 7 and 9 of 80 steps.
SimAgentsSubmission ValidSubmission() {
  SimAgentsSubmission submission;
  SimAgentsScenarioRollouts& rollouts = submission.scenario_rollouts.emplace_back();
  rollouts.scenario_id = "s";
  for (int j = 0; j < kSimAgentsJointScenes; ++j) {
    rollouts.joint_scenes.push_back({{Trajectory(7, 80), Trajectory(9, 80)}});
  }
  submission.submission_type = 1;
  submission.metadata.account_name = "someone@example.com";
  submission.metadata.unique_method_name = "constant velocity";
  submission.metadata.authors = {"A", "B"};
  submission.metadata.affiliation = "nowhere";
  submission.metadata.description = "test";
  submission.metadata.method_link = "https://example.com";
  submission.metadata.uses_lidar_data = true;
  submission.metadata.uses_camera_data = false;
  submission.metadata.uses_public_model_pretraining = true;
  submission.metadata.num_model_parameters = "200K";
  submission.metadata.public_model_names = {"none"};
  submission.acknowledge_complies_with_closed_loop_requirement = true;
  return submission;
}

TEST(SimAgentsSubmissionTest, ReadsTheRealSubmissionAgainstTheRealScenario) {
  if (!std::filesystem::exists(kSubmissionFile) || !std::filesystem::exists(kScenarioFile)) {
    GTEST_SKIP() << "missing " << kSubmissionFile << " or " << kScenarioFile;
  }
  const absl::StatusOr<SimAgentsSubmission> submission = ReadSimAgentsSubmission(kSubmissionFile);
  ASSERT_TRUE(submission.ok()) << submission.status();
  ASSERT_EQ(submission->scenario_rollouts.size(), 1u);
  const SimAgentsScenarioRollouts& rollouts = submission->scenario_rollouts[0];
  EXPECT_EQ(rollouts.scenario_id, "637f20cafde22ff8");
  ASSERT_EQ(rollouts.joint_scenes.size(), 32u);
  for (const SimAgentsJointScene& joint : rollouts.joint_scenes) {
    ASSERT_EQ(joint.trajectories.size(), 50u);
    for (const SimAgentsTrajectory& trajectory : joint.trajectories) {
      EXPECT_EQ(trajectory.x.size(), 80u);
      EXPECT_EQ(trajectory.heading.size(), 80u);
    }
  }
  EXPECT_TRUE(ValidateSimAgentsSubmission(*submission).ok());

  const absl::StatusOr<std::vector<scene::RawScene>> scenes = ReadWoScenarioFile(kScenarioFile);
  ASSERT_TRUE(scenes.ok()) << scenes.status();
  const scene::RawScene& raw = (*scenes)[0];
  std::set<int32_t> valid_at_current;
  for (const scene::RawTrack& track : raw.tracks) {
    if (track.states[10].valid) valid_at_current.insert(static_cast<int32_t>(track.numeric_id));
  }
  EXPECT_EQ(valid_at_current.size(), 50u);
  for (const SimAgentsJointScene& joint : rollouts.joint_scenes) {
    std::set<int32_t> ids;
    for (const SimAgentsTrajectory& trajectory : joint.trajectories) {
      ids.insert(trajectory.object_id);
    }
    EXPECT_EQ(ids, valid_at_current);
  }
  EXPECT_TRUE(ValidateSimAgentsRollouts(rollouts, raw).ok());

  scene::RawScene fewer = raw;
  for (scene::RawTrack& track : fewer.tracks) {
    if (track.states[10].valid) {
      track.states[10].valid = false;
      const absl::Status status = ValidateSimAgentsRollouts(rollouts, fewer);
      EXPECT_THAT(std::string(status.message()),
                  HasSubstr("joint scene 0 object " + track.native_id +
                            ": not a track valid at the current step 10"));
      break;
    }
  }
}

TEST(SimAgentsSubmissionTest, EncodesAndParsesEveryKeptField) {
  const SimAgentsSubmission submission = ValidSubmission();
  const absl::StatusOr<SimAgentsSubmission> parsed =
      ParseSimAgentsSubmission(EncodeSimAgentsSubmission(submission), "memory");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ASSERT_EQ(parsed->scenario_rollouts.size(), 1u);
  ASSERT_EQ(parsed->scenario_rollouts[0].joint_scenes.size(), 32u);
  const SimAgentsTrajectory& nine = parsed->scenario_rollouts[0].joint_scenes[31].trajectories[1];
  EXPECT_EQ(nine.object_id, 9);
  ASSERT_EQ(nine.x.size(), 80u);
  EXPECT_EQ(nine.x[79], 88.0f);
  EXPECT_EQ(nine.y[3], 1.5f);
  EXPECT_EQ(nine.z[0], -1.0f);
  EXPECT_EQ(nine.heading[40], 0.25f);
  EXPECT_EQ(parsed->submission_type, 1);
  EXPECT_EQ(parsed->metadata.account_name, "someone@example.com");
  EXPECT_EQ(parsed->metadata.unique_method_name, "constant velocity");
  EXPECT_THAT(parsed->metadata.authors, ElementsAre("A", "B"));
  EXPECT_EQ(parsed->metadata.affiliation, "nowhere");
  EXPECT_EQ(parsed->metadata.description, "test");
  EXPECT_EQ(parsed->metadata.method_link, "https://example.com");
  EXPECT_TRUE(parsed->metadata.uses_lidar_data);
  EXPECT_FALSE(parsed->metadata.uses_camera_data);
  EXPECT_TRUE(parsed->metadata.uses_public_model_pretraining);
  EXPECT_EQ(parsed->metadata.num_model_parameters, "200K");
  EXPECT_THAT(parsed->metadata.public_model_names, ElementsAre("none"));
  EXPECT_TRUE(parsed->acknowledge_complies_with_closed_loop_requirement);
  EXPECT_TRUE(ValidateSimAgentsSubmission(*parsed).ok());
}

TEST(SimAgentsSubmissionTest, ParsesHandEncodedWireBytes) {
  // scenario_rollouts (field 1) { scenario_id (1) "ab", joint_scenes (2) {
  //   simulated_trajectories (1) { center_x (2) packed [1.0f], object_id (6) 5 } } },
  // submission_type (2) 1. 1.0f is 00 00 80 3f.
  const std::string bytes(
      "\x0a\x10"
      "\x0a\x02"
      "ab"
      "\x12\x0a"
      "\x0a\x08"
      "\x12\x04\x00\x00\x80\x3f"
      "\x30\x05"
      "\x10\x01",
      20);
  const absl::StatusOr<SimAgentsSubmission> parsed = ParseSimAgentsSubmission(bytes, "memory");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ASSERT_EQ(parsed->scenario_rollouts.size(), 1u);
  EXPECT_EQ(parsed->scenario_rollouts[0].scenario_id, "ab");
  ASSERT_EQ(parsed->scenario_rollouts[0].joint_scenes.size(), 1u);
  ASSERT_EQ(parsed->scenario_rollouts[0].joint_scenes[0].trajectories.size(), 1u);
  const SimAgentsTrajectory& trajectory =
      parsed->scenario_rollouts[0].joint_scenes[0].trajectories[0];
  EXPECT_EQ(trajectory.object_id, 5);
  EXPECT_THAT(trajectory.x, ElementsAre(1.0f));
  EXPECT_EQ(parsed->submission_type, 1);
}

TEST(SimAgentsSubmissionTest, ValidationNamesScenarioJointSceneAndObject) {
  struct Case {
    const char* name;
    void (*corrupt)(SimAgentsSubmission*);
    const char* message;
  };
  const Case cases[] = {
      {"no id", [](SimAgentsSubmission* s) { s->scenario_rollouts[0].scenario_id.clear(); },
       "scenario_rollouts[0] has no scenario_id"},
      {"31 scenes", [](SimAgentsSubmission* s) { s->scenario_rollouts[0].joint_scenes.pop_back(); },
       "scenario 's' has 31 joint scenes, expected 32"},
      {"79 steps",
       [](SimAgentsSubmission* s) {
         s->scenario_rollouts[0].joint_scenes[4].trajectories[1].z.pop_back();
       },
       "scenario 's' joint scene 4 object 9: center_z has 79 steps, expected 80"},
      {"duplicate",
       [](SimAgentsSubmission* s) {
         s->scenario_rollouts[0].joint_scenes[2].trajectories[1].object_id = 7;
       },
       "joint scene 2 object 7: simulated more than once"},
      {"extra",
       [](SimAgentsSubmission* s) {
         s->scenario_rollouts[0].joint_scenes[3].trajectories.push_back(Trajectory(11, 80));
       },
       "joint scene 3 object 11: absent from joint scene 0"},
      {"missing",
       [](SimAgentsSubmission* s) {
         s->scenario_rollouts[0].joint_scenes[5].trajectories.pop_back();
       },
       "joint scene 5 object 9: missing"},
  };
  for (const Case& c : cases) {
    SimAgentsSubmission submission = ValidSubmission();
    c.corrupt(&submission);
    const absl::Status status = ValidateSimAgentsSubmission(submission);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.name;
    EXPECT_THAT(std::string(status.message()), HasSubstr(c.message)) << c.name;
  }
}

TEST(SimAgentsSubmissionTest, RejectsBytesThatDoNotParse) {
  const absl::StatusOr<SimAgentsSubmission> parsed =
      ParseSimAgentsSubmission(std::string("\x0a\x7f\x01", 3), "shard-3");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(parsed.status().message()),
              HasSubstr("shard-3: 3 bytes do not parse as a SimAgentsChallengeSubmission"));
}

TEST(SimAgentsSubmissionTest, ReadsFilesWithinTheLimitOnly) {
  const std::string path = TempPath("sim_agents_submission_test.binproto");
  const std::string bytes = EncodeSimAgentsSubmission(ValidSubmission());
  WriteFileBytes(path, bytes);
  EXPECT_TRUE(ReadSimAgentsSubmission(path, bytes.size()).ok());
  const absl::StatusOr<SimAgentsSubmission> limited =
      ReadSimAgentsSubmission(path, bytes.size() - 1);
  ASSERT_FALSE(limited.ok());
  EXPECT_EQ(limited.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_THAT(std::string(limited.status().message()), HasSubstr(path));

  const absl::StatusOr<SimAgentsSubmission> absent =
      ReadSimAgentsSubmission(TempPath("sim_agents_submission_test_absent.binproto"));
  ASSERT_FALSE(absent.ok());
  EXPECT_EQ(absent.status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace trajbench::waymo
