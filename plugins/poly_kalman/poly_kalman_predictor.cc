#include "plugins/poly_kalman/poly_kalman_predictor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "datasets/poly/bernstein.h"
#include "datasets/poly/bernstein_curve.h"
#include "plugins/baseline_common/agent_state.h"
#include "plugins/baseline_common/baseline_info.h"
#include "plugins/baseline_common/config.h"
#include "plugins/baseline_common/finite_output.h"
#include "plugins/baseline_common/path_motion.h"
#include "plugins/baseline_common/request_checks.h"

namespace trajbench::baselines {
namespace {

constexpr char kName[] = "poly_kalman";
constexpr uint32_t kTasks = TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT;
constexpr double kMinMovingSpeed = 0.5;       // m/s
constexpr double kMaxYawRate = 0.8;           // rad/s
constexpr double kYawRateTimeConstant = 3.0;  // seconds
constexpr int kSubsteps = 4;
// Shorter curves make the Bernstein derivatives (which scale with 1 / (s1 - s0)^k) meaningless.
constexpr double kMinCurveDuration = 1e-3;  // seconds

struct Perturbation {
  int speed;     // in units of speed_sigma
  int yaw_rate;  // in units of yaw_rate_sigma
};
constexpr std::array<Perturbation, 13> kPerturbations = {{{0, 0},
                                                          {1, 0},
                                                          {-1, 0},
                                                          {0, 1},
                                                          {0, -1},
                                                          {1, 1},
                                                          {1, -1},
                                                          {-1, 1},
                                                          {-1, -1},
                                                          {2, 0},
                                                          {-2, 0},
                                                          {0, 2},
                                                          {0, -2}}};

struct Kinematics {
  Eigen::Vector2d position;
  double time;  // of the state, relative to the current step
  double heading;
  double speed;
  double yaw_rate;
  double acceleration;
};

bool UsableCurve(const plugin::Scene& scene, int agent) {
  if (scene.raw().history_curve_present == nullptr || !scene.has_history_curve(agent)) return false;
  const int degree = scene.history_curve_degree();
  if (degree < 1 || degree > poly::kMaxBernsteinDegree) return false;
  const double s0 = scene.history_curve_s0(agent);
  const double s1 = scene.history_curve_s1(agent);
  if (!std::isfinite(s0) || !std::isfinite(s1) || !(s1 - s0 >= kMinCurveDuration)) {
    return false;
  }
  const double* points = scene.history_control_points(agent);
  for (int i = 0; i < 2 * (degree + 1); ++i) {
    if (!std::isfinite(points[i])) return false;
  }
  return true;
}

Kinematics InitialKinematics(const plugin::Scene& scene, int agent) {
  const AgentState state = CurrentState(scene, agent);
  Kinematics k{state.position, state.time, state.heading, state.speed, 0.0, 0.0};
  if (!UsableCurve(scene, agent)) return k;
  const int degree = scene.history_curve_degree();
  poly::ControlPoints points(degree + 1, 2);
  const double* raw = scene.history_control_points(agent);
  for (int i = 0; i <= degree; ++i) points.row(i) << raw[2 * i], raw[2 * i + 1];
  const double s1 = scene.history_curve_s1(agent);
  const poly::BernsteinCurve curve(points, scene.history_curve_s0(agent), s1);
  const Eigen::Vector2d velocity = curve.Velocity(s1);
  const Eigen::Vector2d acceleration = curve.Acceleration(s1);
  Kinematics from_curve = k;
  from_curve.position = curve.Position(s1);
  from_curve.time = s1;
  from_curve.speed = std::hypot(velocity.x(), velocity.y());
  if (from_curve.speed >= kMinMovingSpeed) {
    from_curve.heading = std::atan2(velocity.y(), velocity.x());
    const double cross = velocity.x() * acceleration.y() - velocity.y() * acceleration.x();
    from_curve.yaw_rate =
        std::clamp(cross / (from_curve.speed * from_curve.speed), -kMaxYawRate, kMaxYawRate);
  }
  from_curve.acceleration =
      acceleration.dot(Eigen::Vector2d(std::cos(from_curve.heading), std::sin(from_curve.heading)));
  const bool finite = from_curve.position.allFinite() && velocity.allFinite() &&
                      acceleration.allFinite() && std::isfinite(from_curve.speed) &&
                      std::isfinite(from_curve.heading) && std::isfinite(from_curve.yaw_rate) &&
                      std::isfinite(from_curve.acceleration);
  if (finite) k = from_curve;
  return k;
}

double HeadingAt(const Kinematics& k, double yaw_rate, double elapsed) {
  return k.heading +
         yaw_rate * kYawRateTimeConstant * (1.0 - std::exp(-elapsed / kYawRateTimeConstant));
}

}  // namespace

PolyKalmanPredictor::PolyKalmanPredictor(const std::string& config_json) {
  const nlohmann::json config =
      ParseConfig(kName, config_json, {"modes", "speed_sigma", "yaw_rate_sigma"});
  modes_ = ConfigInt(kName, config, "modes", modes_, 1, static_cast<int>(kPerturbations.size()));
  speed_sigma_ = ConfigDouble(kName, config, "speed_sigma", speed_sigma_, 0.0, 20.0);
  yaw_rate_sigma_ = ConfigDouble(kName, config, "yaw_rate_sigma", yaw_rate_sigma_, 0.0, 2.0);
}

plugin::Info PolyKalmanPredictor::Describe() const { return BaselineInfo(kName, kTasks, modes_); }

void PolyKalmanPredictor::Predict(const plugin::Scene& scene, const plugin::Request& request,
                                  plugin::Output& output) {
  CheckRequest(kName, kTasks, scene, request, output);
  const int num_modes = std::min({modes_, request.num_modes(), output.mode_capacity()});
  output.SetNumModes(num_modes);
  const double dt = request.dt();
  const auto agents = request.output_agents();
  for (size_t slot = 0; slot < agents.size(); ++slot) {
    const Kinematics k = InitialKinematics(scene, agents[slot]);
    for (int mode = 0; mode < num_modes; ++mode) {
      const Perturbation& perturbation = kPerturbations[mode];
      const double speed = std::max(0.0, k.speed + perturbation.speed * speed_sigma_);
      const double yaw_rate =
          speed >= kMinMovingSpeed ? k.yaw_rate + perturbation.yaw_rate * yaw_rate_sigma_ : 0.0;
      // Integrate from the state time to each output time (t_j - k.time >= dt).
      Eigen::Vector2d position = k.position;
      double elapsed = 0.0;
      for (int step = 0; step < request.horizon_steps(); ++step) {
        const double target = (step + 1) * dt - k.time;
        const double h = (target - elapsed) / kSubsteps;
        for (int sub = 0; sub < kSubsteps && h > 0.0; ++sub) {
          const double mid = elapsed + 0.5 * h;
          const double travelled = DampedTravel(speed, k.acceleration, elapsed + h) -
                                   DampedTravel(speed, k.acceleration, elapsed);
          const double heading = HeadingAt(k, yaw_rate, mid);
          position += travelled * Eigen::Vector2d(std::cos(heading), std::sin(heading));
          elapsed += h;
        }
        elapsed = std::max(elapsed, target);
        output.Set(mode, static_cast<int>(slot), step, position.x(), position.y(),
                   HeadingAt(k, yaw_rate, elapsed));
      }
    }
    HoldWhereNotFinite(output, static_cast<int>(slot), k.position, k.heading);
  }
  double total = 0.0;
  for (int mode = 0; mode < num_modes; ++mode) {
    const Perturbation& p = kPerturbations[mode];
    total += std::exp(-0.5 * (p.speed * p.speed + p.yaw_rate * p.yaw_rate));
  }
  for (int mode = 0; mode < num_modes; ++mode) {
    const Perturbation& p = kPerturbations[mode];
    output.SetProbability(mode,
                          std::exp(-0.5 * (p.speed * p.speed + p.yaw_rate * p.yaw_rate)) / total);
  }
}

}  // namespace trajbench::baselines

TRAJBENCH_EXPORT_PLUGIN(trajbench::baselines::PolyKalmanPredictor)
