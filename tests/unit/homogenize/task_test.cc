#include "datasets/homogenize/task.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace trajbench::homogenize {
namespace {

using ::testing::HasSubstr;

TEST(TaskTest, NamesAreTheProtocolNames) {
  EXPECT_EQ(TaskName(Task::kMarginal), "marginal");
  EXPECT_EQ(TaskName(Task::kJoint), "joint");
  EXPECT_EQ(TaskName(Task::kSimAgents), "sim-agents");
}

TEST(TaskTest, ParseInvertsTheNames) {
  EXPECT_EQ(ParseTask("marginal").value(), Task::kMarginal);
  EXPECT_EQ(ParseTask("joint").value(), Task::kJoint);
  EXPECT_EQ(ParseTask("sim-agents").value(), Task::kSimAgents);
}

TEST(TaskTest, ParseRejectsOtherStringsNamingThem) {
  for (const char* name : {"", "Marginal", "sim_agents", "joint "}) {
    absl::StatusOr<Task> task = ParseTask(name);
    ASSERT_FALSE(task.ok()) << name;
    EXPECT_EQ(task.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(task.status().message(), HasSubstr(std::string("'") + name + "'"));
  }
}

}  // namespace
}  // namespace trajbench::homogenize
