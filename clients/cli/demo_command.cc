#include "clients/cli/demo_command.h"

#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>

#include "clients/cli/poly_fit_command.h"

namespace trajbench::cli {
namespace {

constexpr int kSteps = 50;
constexpr double kDt = 0.1;
constexpr double kNoise = 0.05;         // [m], position noise of the examples
constexpr double kVelocityNoise = 0.1;  // [m/s]

struct Motion {
  Eigen::Vector2d position;
  Eigen::Vector2d velocity;
};

ExampleTrajectory Sample(const std::string& name, const std::function<Motion(double)>& motion,
                         unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  ExampleTrajectory example{name, {}};
  CsvTrajectory& s = example.samples;
  s.times.resize(kSteps);
  s.positions.resize(kSteps, 2);
  s.velocities.resize(kSteps, 2);
  s.has_velocity = true;
  for (int i = 0; i < kSteps; ++i) {
    const double t = i * kDt;
    const Motion m = motion(t);
    s.times(i) = t;
    s.positions.row(i) = (m.position + kNoise * Eigen::Vector2d(unit(rng), unit(rng))).transpose();
    s.velocities.row(i) =
        (m.velocity + kVelocityNoise * Eigen::Vector2d(unit(rng), unit(rng))).transpose();
  }
  return example;
}

}  // namespace

std::vector<ExampleTrajectory> BuiltInExamples() {
  std::vector<ExampleTrajectory> examples;
  examples.push_back(Sample(
      "cruise at 10 m/s",
      [](double t) {
        return Motion{{10.0 * t, 0.0}, {10.0, 0.0}};
      },
      1));
  examples.push_back(Sample(
      "left turn at 8 m/s, 0.3 rad/s",
      [](double t) {
        const double speed = 8.0;
        const double yaw_rate = 0.3;
        const double radius = speed / yaw_rate;
        const double angle = yaw_rate * t;
        return Motion{{radius * std::sin(angle), radius * (1.0 - std::cos(angle))},
                      {speed * std::cos(angle), speed * std::sin(angle)}};
      },
      2));
  examples.push_back(Sample(
      "braking from 12 m/s at 2.4 m/s^2",
      [](double t) {
        return Motion{{12.0 * t - 1.2 * t * t, 0.0}, {12.0 - 2.4 * t, 0.0}};
      },
      3));
  examples.push_back(Sample(
      "pedestrian crossing at 1.4 m/s",
      [](double t) {
        const double sway = 0.2 * std::sin(1.5 * t);
        return Motion{{sway, 1.4 * t}, {0.3 * std::cos(1.5 * t), 1.4}};
      },
      4));
  return examples;
}

void AddDemoCommand(CLI::App& app, int& exit_code) {
  CLI::App* demo = app.add_subcommand("demo", "Run the demo on the embedded defaults");
  demo->callback([&exit_code] {
    std::cout << "trajbench demo: Bernstein fits of built-in example trajectories\n"
              << "(5 s at 10 Hz, position noise " << kNoise << " m, velocity noise "
              << kVelocityNoise << " m/s)\n";
    struct Method {
      const char* name;
      int degree;
    };
    const Method methods[] = {{"ls", 5}, {"bayes", 5}, {"track", 5}, {"tls", 3}};
    for (const ExampleTrajectory& example : BuiltInExamples()) {
      std::cout << "\n### " << example.name << "\n";
      for (const Method& method : methods) {
        PolyFitRequest request;
        request.method = method.name;
        request.degree = method.degree;
        request.samples = 6;
        request.sigma = kNoise;
        absl::StatusOr<nlohmann::json> result = PolyFit(example.samples, request);
        if (!result.ok()) {
          std::cerr << "trajbench demo: " << example.name << " (" << method.name
                    << "): " << result.status().message() << "\n";
          exit_code = 1;
          return;
        }
        std::cout << "\n" << FormatPolyFit(*result);
      }
    }
  });
}

}  // namespace trajbench::cli
