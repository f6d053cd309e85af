#include "clients/cli/poly_fit_command.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "clients/cli/app.h"

namespace trajbench::cli {
namespace {

// x(t) = 1 + 2 t + t^2 / 2, y(t) = 3 t over [0, 4] s. With tau = t / 4: x = 1 + 8 tau + 8 tau^2,
// whose degree-2 Bernstein control points are 1, 1 + 8 / 2 = 5, 1 + 8 + 8 = 17; y = 12 tau has
// 0, 6, 12.
CsvTrajectory Quadratic() {
  std::string text = "t,x,y\n";
  for (int i = 0; i <= 8; ++i) {
    const double t = 0.5 * i;
    text += std::to_string(t) + "," + std::to_string(1 + 2 * t + 0.5 * t * t) + "," +
            std::to_string(3 * t) + "\n";
  }
  return *ParseCsvTrajectory(text, "quadratic");
}

TEST(PolyFitTest, LeastSquaresQuadraticByHand) {
  PolyFitRequest request;
  request.method = "ls";
  request.degree = 2;
  request.samples = 5;
  absl::StatusOr<nlohmann::json> result = PolyFit(Quadratic(), request);
  ASSERT_TRUE(result.ok()) << result.status();
  const nlohmann::json& r = *result;
  EXPECT_EQ(r["degree"], 2);
  EXPECT_EQ(r["method"], "ls");
  EXPECT_DOUBLE_EQ(r["t0"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(r["t1"].get<double>(), 4.0);
  const double expected[3][2] = {{1, 0}, {5, 6}, {17, 12}};
  ASSERT_EQ(r["control_points"].size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r["control_points"][i][0].get<double>(), expected[i][0], 1e-9);
    EXPECT_NEAR(r["control_points"][i][1].get<double>(), expected[i][1], 1e-9);
  }
  EXPECT_NEAR(r["afe"].get<double>(), 0.0, 1e-9);
  ASSERT_EQ(r["samples"].size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const nlohmann::json& s = r["samples"][i];
    const double t = i;  // evenly spaced over [0, 4], endpoints included
    EXPECT_NEAR(s["t"].get<double>(), t, 1e-12);
    EXPECT_NEAR(s["x"].get<double>(), 1 + 2 * t + 0.5 * t * t, 1e-9);
    EXPECT_NEAR(s["y"].get<double>(), 3 * t, 1e-9);
    EXPECT_NEAR(s["vx"].get<double>(), 2 + t, 1e-9);
    EXPECT_NEAR(s["vy"].get<double>(), 3.0, 1e-9);
    EXPECT_NEAR(s["ax"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(s["ay"].get<double>(), 0.0, 1e-9);
  }
}

TEST(PolyFitTest, EveryMethodFitsTheQuadratic) {
  for (const char* method : {"bayes", "tls", "track"}) {
    PolyFitRequest request;
    request.method = method;
    request.degree = std::string(method) == "tls" ? 3 : 5;
    request.sigma = 0.01;
    absl::StatusOr<nlohmann::json> result = PolyFit(Quadratic(), request);
    ASSERT_TRUE(result.ok()) << method << ": " << result.status();
    // Exact data: every method ends up within a few centimetres of the samples.
    EXPECT_LT((*result)["afe"].get<double>(), 0.05) << method;
    EXPECT_EQ((*result)["method"], method);
  }
}

TEST(PolyFitTest, RejectsBadRequests) {
  PolyFitRequest request;
  request.degree = 0;
  EXPECT_FALSE(PolyFit(Quadratic(), request).ok());
  request.degree = 3;
  request.method = "track";
  EXPECT_NE(PolyFit(Quadratic(), request).status().message().find("degree-5"), std::string::npos);
  request.method = "ls";
  request.samples = 0;
  EXPECT_FALSE(PolyFit(Quadratic(), request).ok());
  request.samples = 3;
  request.degree = 9;  // nine data rows cannot determine ten control points
  EXPECT_FALSE(PolyFit(Quadratic(), request).ok());
}

int RunCli(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  return RunApp(static_cast<int>(argv.size()), argv.data());
}

TEST(PolyFitCommandTest, PrintsJsonAndReportsErrorsByExitCode) {
  const std::string path = ::testing::TempDir() + "/poly_fit_command_test.csv";
  {
    std::ofstream file(path);
    file << "t,x,y\n0,0,0\n1,1,0\n2,2,0\n3,3,0\n";
  }
  ::testing::internal::CaptureStdout();
  const int code = RunCli(
      {"trajbench", "poly", "fit", "--csv", path, "--degree", "1", "--samples", "3", "--json"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 0);
  const nlohmann::json parsed = nlohmann::json::parse(out);
  EXPECT_NEAR(parsed["samples"][1]["x"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(parsed["samples"][1]["vx"].get<double>(), 1.0, 1e-9);

  ::testing::internal::CaptureStderr();
  EXPECT_EQ(RunCli({"trajbench", "poly", "fit", "--csv", "/nonexistent.csv", "--degree", "1"}), 1);
  EXPECT_NE(::testing::internal::GetCapturedStderr().find("/nonexistent.csv"), std::string::npos);
  ::testing::internal::CaptureStderr();
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(RunCli({"trajbench", "poly", "fit", "--csv", path, "--degree", "1", "--method", "x"}),
            2);
  ::testing::internal::GetCapturedStdout();
  ::testing::internal::GetCapturedStderr();
  std::remove(path.c_str());
}

}  // namespace
}  // namespace trajbench::cli
