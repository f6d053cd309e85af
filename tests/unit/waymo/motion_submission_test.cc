#include "datasets/waymo/motion_submission.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <string>

#include "waymo/motion_submission.pb.h"

namespace trajbench::waymo {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::string TempPath(const std::string& name) { return testing::TempDir() + "/" + name; }

MotionScoredTrajectory Scored(float confidence, int points) {
  MotionScoredTrajectory trajectory;
  trajectory.confidence = confidence;
  for (int i = 0; i < points; ++i) {
    trajectory.x.push_back(static_cast<float>(i));
    trajectory.y.push_back(-0.5f * static_cast<float>(i));
  }
  return trajectory;
}

// Scenario "m" with object 3 (6 trajectories) and object 4 (1 trajectory) of 16 points.
MotionSubmission ValidSubmission() {
  MotionSubmission submission;
  MotionScenarioPredictions& scenario = submission.scenarios.emplace_back();
  scenario.scenario_id = "m";
  MotionObjectPrediction& three = scenario.objects.emplace_back();
  three.object_id = 3;
  for (int k = 0; k < 6; ++k) three.trajectories.push_back(Scored(0.1f * (k + 1), 16));
  scenario.objects.push_back({4, {Scored(1.0f, 16)}});
  submission.submission_type = 1;
  submission.metadata.account_name = "someone@example.com";
  submission.metadata.unique_method_name = "cv";
  submission.metadata.authors = {"C"};
  submission.metadata.num_model_parameters = "0";
  submission.metadata.uses_camera_data = true;
  return submission;
}

TEST(MotionSubmissionTest, EncodesAndParsesEveryKeptField) {
  const absl::StatusOr<MotionSubmission> parsed =
      ParseMotionSubmission(EncodeMotionSubmission(ValidSubmission()), "memory");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ASSERT_EQ(parsed->scenarios.size(), 1u);
  const MotionScenarioPredictions& scenario = parsed->scenarios[0];
  EXPECT_EQ(scenario.scenario_id, "m");
  ASSERT_EQ(scenario.objects.size(), 2u);
  EXPECT_EQ(scenario.objects[0].object_id, 3);
  ASSERT_EQ(scenario.objects[0].trajectories.size(), 6u);
  EXPECT_EQ(scenario.objects[0].trajectories[5].confidence, 0.1f * 6);
  EXPECT_EQ(scenario.objects[0].trajectories[5].x[15], 15.0f);
  EXPECT_EQ(scenario.objects[0].trajectories[5].y[2], -1.0f);
  EXPECT_EQ(scenario.objects[1].object_id, 4);
  EXPECT_EQ(parsed->submission_type, 1);
  EXPECT_EQ(parsed->metadata.account_name, "someone@example.com");
  EXPECT_EQ(parsed->metadata.unique_method_name, "cv");
  EXPECT_THAT(parsed->metadata.authors, ElementsAre("C"));
  EXPECT_EQ(parsed->metadata.num_model_parameters, "0");
  EXPECT_TRUE(parsed->metadata.uses_camera_data);
  EXPECT_FALSE(parsed->metadata.uses_lidar_data);
  EXPECT_TRUE(ValidateMotionSubmission(*parsed).ok());
}

TEST(MotionSubmissionTest, ParsesHandEncodedWireBytes) {
  // scenario_predictions (1) { scenario_id (1) "z", single_predictions (2) { predictions (1) {
  //   object_id (1) 8, trajectories (2) { trajectory (1) { center_x (2) packed [2.0f] },
  //   confidence (2) 0.5f } } } }. 2.0f = 00 00 00 40, 0.5f = 00 00 00 3f.
  const std::string bytes(
      "\x0a\x18"
      "\x0a\x01"
      "z"
      "\x12\x13"
      "\x0a\x11"
      "\x08\x08"
      "\x12\x0d"
      "\x0a\x06"
      "\x12\x04\x00\x00\x00\x40"
      "\x15\x00\x00\x00\x3f",
      26);
  const absl::StatusOr<MotionSubmission> parsed = ParseMotionSubmission(bytes, "memory");
  ASSERT_TRUE(parsed.ok()) << parsed.status();
  ASSERT_EQ(parsed->scenarios.size(), 1u);
  EXPECT_EQ(parsed->scenarios[0].scenario_id, "z");
  ASSERT_EQ(parsed->scenarios[0].objects.size(), 1u);
  EXPECT_EQ(parsed->scenarios[0].objects[0].object_id, 8);
  ASSERT_EQ(parsed->scenarios[0].objects[0].trajectories.size(), 1u);
  EXPECT_EQ(parsed->scenarios[0].objects[0].trajectories[0].confidence, 0.5f);
  EXPECT_THAT(parsed->scenarios[0].objects[0].trajectories[0].x, ElementsAre(2.0f));
}

TEST(MotionSubmissionTest, ValidationNamesScenarioAndObject) {
  struct Case {
    const char* name;
    void (*corrupt)(MotionSubmission*);
    const char* message;
  };
  const Case cases[] = {
      {"no id", [](MotionSubmission* s) { s->scenarios[0].scenario_id.clear(); },
       "scenario_predictions[0] has no scenario_id"},
      {"twice", [](MotionSubmission* s) { s->scenarios.push_back(s->scenarios[0]); },
       "scenario 'm' appears more than once"},
      {"object twice", [](MotionSubmission* s) { s->scenarios[0].objects[1].object_id = 3; },
       "scenario 'm' object 3: predicted more than once"},
      {"seven",
       [](MotionSubmission* s) {
         s->scenarios[0].objects[0].trajectories.push_back(Scored(0.0f, 16));
       },
       "scenario 'm' object 3: 7 trajectories, expected 1 to 6"},
      {"none", [](MotionSubmission* s) { s->scenarios[0].objects[1].trajectories.clear(); },
       "object 4: 0 trajectories"},
      {"15 points",
       [](MotionSubmission* s) { s->scenarios[0].objects[1].trajectories[0].y.pop_back(); },
       "object 4 trajectory 0: 16 center_x and 15 center_y points, expected 16"},
      {"nan",
       [](MotionSubmission* s) {
         s->scenarios[0].objects[0].trajectories[2].confidence =
             std::numeric_limits<float>::quiet_NaN();
       },
       "object 3 trajectory 2: confidence is not finite"},
  };
  for (const Case& c : cases) {
    MotionSubmission submission = ValidSubmission();
    c.corrupt(&submission);
    const absl::Status status = ValidateMotionSubmission(submission);
    EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument) << c.name;
    EXPECT_THAT(std::string(status.message()), HasSubstr(c.message)) << c.name;
  }
}

TEST(MotionSubmissionTest, RejectsJointPredictionsAndBadBytes) {
  MotionChallengeSubmission proto;
  ChallengeScenarioPredictions* predictions = proto.add_scenario_predictions();
  predictions->set_scenario_id("joint");
  predictions->mutable_joint_prediction()->add_joint_trajectories()->set_confidence(1.0f);
  const absl::StatusOr<MotionSubmission> joint =
      ParseMotionSubmission(proto.SerializeAsString(), "file.bin");
  ASSERT_FALSE(joint.ok());
  EXPECT_EQ(joint.status().code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(joint.status().message()),
              HasSubstr("file.bin: scenario_predictions[0] (scenario 'joint')"));

  const absl::StatusOr<MotionSubmission> bad =
      ParseMotionSubmission(std::string("\x0a\x05\x01", 3), "file.bin");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_THAT(std::string(bad.status().message()), HasSubstr("file.bin: 3 bytes do not parse"));
}

TEST(MotionSubmissionTest, ReadsAFile) {
  const std::string path = TempPath("motion_submission_test.bin");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    const std::string bytes = EncodeMotionSubmission(ValidSubmission());
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    ASSERT_TRUE(out.good());
  }
  const absl::StatusOr<MotionSubmission> read = ReadMotionSubmission(path);
  ASSERT_TRUE(read.ok()) << read.status();
  ASSERT_EQ(read->scenarios.size(), 1u);
  EXPECT_EQ(read->scenarios[0].objects.size(), 2u);
  const absl::StatusOr<MotionSubmission> limited = ReadMotionSubmission(path, 10);
  EXPECT_EQ(limited.status().code(), absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace trajbench::waymo
