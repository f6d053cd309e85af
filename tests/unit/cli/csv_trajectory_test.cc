#include "clients/cli/csv_trajectory.h"

#include <gtest/gtest.h>

#include <string>

namespace trajbench::cli {
namespace {

TEST(CsvTrajectoryTest, ReadsHeaderCommentsAndBlankLines) {
  const std::string text =
      "t,x,y,vx,vy\n"
      "# a comment\n"
      "0.0, 1.5, -2, 3, 4\n"
      "\n"
      "0.1,1.8,-1.6,3,4\r\n"
      "+0.2,2.1,-1.2,3.0,4.0\n";
  absl::StatusOr<CsvTrajectory> csv = ParseCsvTrajectory(text, "in.csv");
  ASSERT_TRUE(csv.ok()) << csv.status();
  ASSERT_EQ(csv->times.size(), 3);
  EXPECT_TRUE(csv->has_velocity);
  EXPECT_DOUBLE_EQ(csv->times(2), 0.2);
  EXPECT_DOUBLE_EQ(csv->positions(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(csv->positions(0, 1), -2.0);
  EXPECT_DOUBLE_EQ(csv->velocities(1, 1), 4.0);
}

TEST(CsvTrajectoryTest, ThreeColumnsWithoutHeader) {
  absl::StatusOr<CsvTrajectory> csv = ParseCsvTrajectory("0,0,0\n1,1,1\n", "in.csv");
  ASSERT_TRUE(csv.ok()) << csv.status();
  EXPECT_FALSE(csv->has_velocity);
  EXPECT_EQ(csv->positions.rows(), 2);
}

void ExpectError(const std::string& text, const std::string& fragment) {
  absl::StatusOr<CsvTrajectory> csv = ParseCsvTrajectory(text, "bad.csv");
  ASSERT_FALSE(csv.ok()) << text;
  EXPECT_EQ(csv.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(csv.status().message().find(fragment), std::string::npos)
      << "message '" << csv.status().message() << "' lacks '" << fragment << "'";
}

TEST(CsvTrajectoryTest, ErrorsNameTheFileLineAndProblem) {
  ExpectError("t,x,y\n0,1,2\n1,2\n", "bad.csv:3: expected 3 (t,x,y) or 5");
  ExpectError("0,1,2\n1,2,3,4,5\n", "bad.csv:2: row has 5 fields but earlier rows have 3");
  ExpectError("0,1,2\n1,abc,3\n", "bad.csv:2: field 2 ('abc') is not a finite number");
  ExpectError("0,1,2\n1,nan,3\n", "field 2 ('nan')");
  ExpectError("0,1,2\n1,1e999,3\n", "field 2");
  ExpectError("0,1,2\n0,2,3\n", "bad.csv:2: time 0 does not follow");
  ExpectError("t,x,y\n0,1,2\n", "need at least 2 data rows, found 1");
  ExpectError("", "found 0");
  ExpectError("0,1,2\nt,x,y\n", "bad.csv:2: field 1 ('t')");
}

TEST(CsvTrajectoryTest, MissingFileIsNamed) {
  absl::StatusOr<CsvTrajectory> csv = ReadCsvTrajectory("/nonexistent/trajectory.csv");
  ASSERT_FALSE(csv.ok());
  EXPECT_NE(csv.status().message().find("/nonexistent/trajectory.csv"), std::string::npos);
}

}  // namespace
}  // namespace trajbench::cli
