#include "datasets/synthetic/scene_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "datasets/argoverse2/a2_agent_type.h"
#include "datasets/argoverse2/a2_time_axis.h"
#include "datasets/poly/observation_noise.h"
#include "datasets/synthetic/a2_native_map.h"
#include "datasets/synthetic/map_frame.h"
#include "datasets/synthetic/random.h"
#include "datasets/synthetic/road_network.h"
#include "datasets/synthetic/traffic.h"
#include "datasets/synthetic/wo_native_map.h"

namespace trajbench::synthetic {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxAttempts = 32;
constexpr double kHeadingNoise = 0.01;   // [rad]
constexpr double kVelocityNoise = 0.05;  // [m/s]
constexpr double kSizeNoise = 0.02;      // [m], WO box sizes per state
constexpr double kMinFocalTravel = 5.0;  // [m]
constexpr int kWoFutureSteps = 41;       // the homogenized WO target window: steps 49..89
constexpr int kWoTargetStep = 49;

// Stream labels of the independent random streams of one attempt.
enum Stream : uint64_t {
  kNetworkStream = 1,
  kTrafficStream,
  kMapStream,
  kSensorStream,
  kLabelStream
};

bool IsVehicle(AgentKind kind) {
  return kind == AgentKind::kCar || kind == AgentKind::kBus || kind == AgentKind::kMotorcycle;
}

bool IsDynamic(AgentKind kind) {
  return kind != AgentKind::kParkedCar && kind != AgentKind::kStaticObject;
}

absl::Status CheckNoise(const SyntheticNoise& noise) {
  const poly::PolarNoise& p = noise.non_ego;
  const std::array<std::pair<const char*, double>, 6> non_negative = {
      {{"ego.sigma_diag", noise.ego.sigma_diag},
       {"non_ego.sigma_psi", p.sigma_psi},
       {"non_ego.b0", p.b0},
       {"non_ego.b1", p.b1},
       {"non_ego.b2", p.b2},
       {"non_ego.sigma_c", p.sigma_c}}};
  for (const auto& [name, value] : non_negative) {
    if (!std::isfinite(value) || value < 0.0) {
      return absl::InvalidArgumentError(
          absl::StrCat("synthetic noise field ", name, " must be finite and >= 0, got ", value));
    }
  }
  const double variance = noise.ego.sigma_diag * noise.ego.sigma_diag;
  if (!std::isfinite(noise.ego.sigma_cov) || std::abs(noise.ego.sigma_cov) > variance) {
    return absl::InvalidArgumentError(
        absl::StrCat("synthetic noise field ego.sigma_cov must be finite with |sigma_cov| <= "
                     "sigma_diag^2, got ",
                     noise.ego.sigma_cov));
  }
  return absl::OkStatus();
}

std::string A2TypeName(AgentKind kind, Rng& rng) {
  switch (kind) {
    case AgentKind::kCar:
    case AgentKind::kParkedCar:
      return "vehicle";
    case AgentKind::kBus:
      return "bus";
    case AgentKind::kMotorcycle:
      return "motorcyclist";
    case AgentKind::kCyclist:
      return "cyclist";
    case AgentKind::kPedestrian:
      return "pedestrian";
    case AgentKind::kStaticObject: {
      static constexpr std::array<const char*, 4> kNames = {"static", "background", "construction",
                                                            "riderless_bicycle"};
      return kNames[rng.UniformInt(0, 3)];
    }
  }
  return "unknown";
}

std::pair<std::string, scene::AgentType> WoType(AgentKind kind) {
  if (kind == AgentKind::kCyclist) return {"TYPE_CYCLIST", scene::AgentType::kCyclist};
  if (kind == AgentKind::kPedestrian) return {"TYPE_PEDESTRIAN", scene::AgentType::kPedestrian};
  if (kind == AgentKind::kStaticObject) return {"TYPE_OTHER", scene::AgentType::kOther};
  return {"TYPE_VEHICLE", scene::AgentType::kVehicle};
}

std::string A2ScenarioId(Rng& rng) {
  const uint64_t hi = rng.Next();
  const uint64_t lo = rng.Next();
  return absl::StrFormat("%08x-%04x-4%03x-%04x-%012x", hi >> 32, (hi >> 16) & 0xffff, hi & 0xfff,
                         0x8000 | (lo >> 48 & 0x3fff), lo & 0xffffffffffffULL);
}

// One track to be written: an agent over a set of steps.
struct TrackPlan {
  int agent = 0;
  std::vector<bool> valid;
  std::optional<scene::A2TrackCategory> category;
};

int CountValid(const std::vector<bool>& valid, int from, int to) {
  int count = 0;
  for (int k = std::max(from, 0); k < std::min(to, static_cast<int>(valid.size())); ++k) {
    count += valid[k] ? 1 : 0;
  }
  return count;
}

bool AllValid(const std::vector<bool>& valid, int from, int to) {
  return CountValid(valid, from, to) == std::min(to, static_cast<int>(valid.size())) - from;
}

class SceneAssembler {
 public:
  SceneAssembler(const SyntheticOptions& options, const SyntheticNoise& noise, int64_t index,
                 int attempt)
      : options_(options),
        noise_(noise),
        config_(GetDomainConfig(options.domain)),
        a2_(options.domain == Domain::kA2),
        base_seed_(DeriveSeed(options.seed, static_cast<uint64_t>(index) * 2 + (a2_ ? 0 : 1),
                              static_cast<uint64_t>(attempt))),
        pedestrian_noise_(ScalePolarNoise(
            noise.non_ego, TypeNoiseScale(options.domain, scene::AgentType::kPedestrian))),
        cyclist_noise_(ScalePolarNoise(
            noise.non_ego, TypeNoiseScale(options.domain, scene::AgentType::kCyclist))) {}

  // nullopt when this layout has no focal track / target candidate.
  absl::StatusOr<std::optional<SceneWithTruth>> Assemble();

 private:
  Rng StreamRng(Stream stream) const { return Rng(DeriveSeed(base_seed_, stream, 0)); }
  void Simulate();
  void ComputeVisibility();
  scene::RawState TruthState(int agent, int step) const;
  scene::RawState Observe(int agent, const scene::RawState& truth, int step, scene::AgentType type,
                          Rng& sensor) const;
  bool PlanA2Tracks(Rng& rng);
  bool PlanWoTracks(Rng& rng);
  void FillTracks(Rng& rng);
  void FillA2Header(Rng& rng);
  void FillWoHeader(Rng& rng);

  const SyntheticOptions& options_;
  const SyntheticNoise& noise_;
  const DomainConfig& config_;
  const bool a2_;
  const uint64_t base_seed_;
  const poly::PolarNoise pedestrian_noise_;
  const poly::PolarNoise cyclist_noise_;
  RoadNetwork network_;
  Traffic traffic_;
  MapFrame frame_;
  NativeMap map_;
  std::vector<std::vector<bool>> visible_;  // per agent, per step
  std::vector<TrackPlan> plans_;
  int ego_plan_ = -1;
  int focal_plan_ = -1;
  std::vector<std::pair<int, scene::WoDifficulty>> targets_;  // WO: plan indices
  std::vector<int> interesting_;                              // WO: plan indices
  SceneWithTruth result_;
};

void SceneAssembler::Simulate() {
  Rng network_rng = StreamRng(kNetworkStream);
  network_ = GenerateRoadNetwork(config_, network_rng);
  Rng traffic_rng = StreamRng(kTrafficStream);
  traffic_ = SimulateTraffic(network_, config_, traffic_rng);
  Rng map_rng = StreamRng(kMapStream);
  frame_.rotation = map_rng.Uniform(-kPi, kPi);
  frame_.translation = Eigen::Vector2d(map_rng.Uniform(-1.0, 1.0), map_rng.Uniform(-1.0, 1.0)) *
                       config_.max_map_offset;
  frame_.ground_z = a2_ ? map_rng.Uniform(-20.0, 250.0) : map_rng.Uniform(-30.0, 300.0);
  frame_.ground_slope = Eigen::Vector2d(map_rng.Normal(0.0, 0.01), map_rng.Normal(0.0, 0.01));
  map_ = a2_ ? BuildA2Map(network_, config_, frame_, map_rng)
             : BuildWoMap(network_, config_, frame_, map_rng);
}

void SceneAssembler::ComputeVisibility() {
  const std::vector<TruthSample>& ego = traffic_.agents[traffic_.ego].samples;
  visible_.assign(traffic_.agents.size(), std::vector<bool>(config_.num_steps, false));
  for (size_t i = 0; i < traffic_.agents.size(); ++i) {
    for (int k = 0; k < config_.num_steps; ++k) {
      visible_[i][k] = static_cast<int>(i) == traffic_.ego ||
                       (traffic_.agents[i].samples[k].position - ego[k].position).norm() <=
                           config_.sensing_range;
    }
  }
}

scene::RawState SceneAssembler::TruthState(int agent, int step) const {
  const SimulatedAgent& a = traffic_.agents[agent];
  const TruthSample& sample = a.samples[step];
  scene::RawState state;
  state.valid = true;
  const Eigen::Vector2d p = frame_.ToMap(sample.position);
  state.x = p.x();
  state.y = p.y();
  state.heading = frame_.HeadingToMap(sample.heading);
  state.vx = sample.speed * std::cos(state.heading);
  state.vy = sample.speed * std::sin(state.heading);
  state.length = a.length;
  state.width = a.width;
  state.height = a.height;
  if (!a2_) state.z = frame_.GroundZ(sample.position) + a.height / 2;
  return state;
}

scene::RawState SceneAssembler::Observe(int agent, const scene::RawState& truth, int step,
                                        scene::AgentType type, Rng& sensor) const {
  scene::RawState state = truth;
  Eigen::Matrix2d covariance;
  if (agent == traffic_.ego) {
    covariance = poly::EgoPositionCovariance(noise_.ego);
  } else {
    const std::vector<scene::RawState>& ego = result_.ego_truth;
    const poly::PolarNoise& polar = type == scene::AgentType::kPedestrian ? pedestrian_noise_
                                    : type == scene::AgentType::kCyclist  ? cyclist_noise_
                                                                          : noise_.non_ego;
    covariance = poly::NonEgoPositionCovariance(polar, Eigen::Vector2d(truth.x, truth.y),
                                                Eigen::Vector2d(ego[step].x, ego[step].y),
                                                ego[step].heading);
  }
  const Eigen::Vector2d offset = SampleGaussian2(covariance, sensor);
  state.x += offset.x();
  state.y += offset.y();
  state.heading = std::remainder(state.heading + sensor.Normal(0.0, kHeadingNoise), 2.0 * kPi);
  state.vx += sensor.Normal(0.0, kVelocityNoise);
  state.vy += sensor.Normal(0.0, kVelocityNoise);
  if (a2_) {
    state.length = 0.0;
    state.width = 0.0;
    state.height = 0.0;
  } else {
    state.x = static_cast<float>(state.x);
    state.y = static_cast<float>(state.y);
    state.z = static_cast<float>(state.z);
    state.heading = static_cast<float>(state.heading);
    state.vx = static_cast<float>(state.vx);
    state.vy = static_cast<float>(state.vy);
    state.length = static_cast<float>(state.length + sensor.Normal(0.0, kSizeNoise));
    state.width = static_cast<float>(state.width + sensor.Normal(0.0, kSizeNoise));
    state.height = static_cast<float>(state.height + sensor.Normal(0.0, kSizeNoise));
  }
  return state;
}

double TravelledDistance(const SimulatedAgent& agent) {
  double distance = 0.0;
  for (size_t k = 1; k < agent.samples.size(); ++k) {
    distance += (agent.samples[k].position - agent.samples[k - 1].position).norm();
  }
  return distance;
}

bool SceneAssembler::PlanA2Tracks(Rng& rng) {
  const int n = config_.num_steps;
  const int current = config_.current_step;
  // Focal: a moving agent observed at every step, preferably a vehicle.
  std::vector<int> vehicles;
  std::vector<int> others;
  for (int i = 0; i < static_cast<int>(traffic_.agents.size()); ++i) {
    const SimulatedAgent& a = traffic_.agents[i];
    if (i == traffic_.ego || !IsDynamic(a.kind) || !AllValid(visible_[i], 0, n)) continue;
    if (TravelledDistance(a) < kMinFocalTravel) continue;
    (IsVehicle(a.kind) ? vehicles : others).push_back(i);
  }
  const std::vector<int>& pool = !vehicles.empty() && rng.Bernoulli(0.9) ? vehicles
                                 : others.empty()                        ? vehicles
                                                                         : others;
  if (pool.empty()) return false;
  const int focal = pool[rng.UniformInt(0, static_cast<int>(pool.size()) - 1)];
  int scored_left = rng.UniformInt(0, 4);
  for (int i = 0; i < static_cast<int>(traffic_.agents.size()); ++i) {
    std::vector<bool> valid = visible_[i];
    if (CountValid(valid, 0, n) == 0) continue;
    const SimulatedAgent& a = traffic_.agents[i];
    if (i == traffic_.ego) {
      ego_plan_ = static_cast<int>(plans_.size());
      plans_.push_back({i, valid, scene::A2TrackCategory::kUnscoredTrack});
      continue;
    }
    if (i == focal) {
      focal_plan_ = static_cast<int>(plans_.size());
      plans_.push_back({i, valid, scene::A2TrackCategory::kFocalTrack});
      continue;
    }
    if (IsDynamic(a.kind) && AllValid(valid, 0, n) && scored_left > 0 && rng.Bernoulli(0.6)) {
      --scored_left;
      plans_.push_back({i, valid, scene::A2TrackCategory::kScoredTrack});
      continue;
    }
    // The tracker loses some tracks and starts new ones: split at a random step.
    std::vector<std::vector<bool>> pieces;
    if (CountValid(valid, 0, n) >= 30 && rng.Bernoulli(0.35)) {
      const int cut = rng.UniformInt(10, n - 10);
      const int gap = rng.UniformInt(1, 6);
      std::vector<bool> first(n, false);
      std::vector<bool> second(n, false);
      for (int k = 0; k < n; ++k) {
        if (k < cut) first[k] = valid[k];
        if (k >= cut + gap) second[k] = valid[k];
      }
      pieces = {first, second};
    } else {
      pieces = {valid};
    }
    for (std::vector<bool>& piece : pieces) {
      if (CountValid(piece, 0, n) == 0) continue;
      const bool history = AllValid(piece, 0, current + 1);
      plans_.push_back({i, std::move(piece),
                        history ? scene::A2TrackCategory::kUnscoredTrack
                                : scene::A2TrackCategory::kTrackFragment});
    }
  }
  return true;
}

bool SceneAssembler::PlanWoTracks(Rng& rng) {
  const int n = config_.num_steps;
  const int current = config_.current_step;
  for (int i = 0; i < static_cast<int>(traffic_.agents.size()); ++i) {
    std::vector<bool> valid = visible_[i];
    if (CountValid(valid, 0, n) == 0) continue;
    if (i == traffic_.ego) {
      ego_plan_ = static_cast<int>(plans_.size());
    } else if (rng.Bernoulli(0.08)) {
      // A short occlusion.
      const int start = rng.UniformInt(0, n - 1);
      const int length = rng.UniformInt(2, 8);
      for (int k = start; k < std::min(n, start + length); ++k) valid[k] = false;
      if (CountValid(valid, 0, n) == 0) continue;
    }
    plans_.push_back({i, std::move(valid), std::nullopt});
  }
  // Target candidates: dynamic agents valid at the current step.
  std::vector<int> full;
  std::vector<int> partial;
  const int future_end = kWoTargetStep + kWoFutureSteps;
  for (int p = 0; p < static_cast<int>(plans_.size()); ++p) {
    const TrackPlan& plan = plans_[p];
    if (p == ego_plan_ || !IsDynamic(traffic_.agents[plan.agent].kind) || !plan.valid[current]) {
      continue;
    }
    (AllValid(plan.valid, kWoTargetStep, future_end) ? full : partial).push_back(p);
  }
  const bool dropped = rng.Bernoulli(0.15);
  if (dropped && partial.empty() && !full.empty()) {
    // Occlude one candidate inside the target window.
    const int p = full[rng.UniformInt(0, static_cast<int>(full.size()) - 1)];
    const int start = rng.UniformInt(kWoTargetStep + 1, future_end - 4);
    for (int k = start; k < start + 3; ++k) plans_[p].valid[k] = false;
    full.erase(std::find(full.begin(), full.end(), p));
    partial.push_back(p);
  }
  std::vector<int>& pool = dropped ? partial : full;
  if (pool.empty()) return false;
  for (size_t i = pool.size(); i > 1; --i) {
    std::swap(pool[i - 1], pool[rng.UniformInt(0, static_cast<int>(i) - 1)]);
  }
  const bool with_sdc = rng.Bernoulli(0.3);
  const int wanted = std::min<int>(rng.UniformInt(1, with_sdc ? 7 : 8), pool.size());
  for (int i = 0; i < wanted; ++i) {
    const scene::WoDifficulty difficulty =
        rng.Bernoulli(0.7) ? scene::WoDifficulty::kLevel1 : scene::WoDifficulty::kLevel2;
    targets_.push_back({pool[i], difficulty});
  }
  if (with_sdc) {
    const int position = rng.UniformInt(1, static_cast<int>(targets_.size()));
    targets_.insert(targets_.begin() + position, {ego_plan_, scene::WoDifficulty::kLevel1});
  }
  if (targets_.size() >= 2 && rng.Bernoulli(0.3)) {
    interesting_ = {targets_[0].first, targets_[1].first};
  }
  return true;
}

void SceneAssembler::FillTracks(Rng& rng) {
  Rng sensor = StreamRng(kSensorStream);
  const int n = config_.num_steps;
  result_.ego_truth.resize(n);
  for (int k = 0; k < n; ++k) result_.ego_truth[k] = TruthState(traffic_.ego, k);
  // Track ids: A2 increasing decimal numbers, WO distinct int32 values in random order.
  std::vector<int64_t> ids;
  int64_t next = rng.UniformInt(10'000, 300'000);
  for (size_t p = 0; p < plans_.size(); ++p) {
    ids.push_back(next);
    next += rng.UniformInt(1, a2_ ? 40 : 90);
  }
  if (!a2_) {
    for (size_t i = ids.size(); i > 1; --i) {
      std::swap(ids[i - 1], ids[rng.UniformInt(0, static_cast<int>(i) - 1)]);
    }
  }
  for (size_t p = 0; p < plans_.size(); ++p) {
    const TrackPlan& plan = plans_[p];
    const SimulatedAgent& agent = traffic_.agents[plan.agent];
    scene::RawTrack track;
    if (a2_) {
      track.native_type = A2TypeName(agent.kind, rng);
      track.type = argoverse2::A2AgentType(track.native_type);
    } else {
      std::tie(track.native_type, track.type) = WoType(agent.kind);
    }
    const scene::AgentType type = track.type;
    if (a2_ && static_cast<int>(p) == ego_plan_) {
      track.native_id = "AV";
      track.numeric_id = -1;
    } else {
      track.native_id = std::to_string(ids[p]);
      track.numeric_id = ids[p];
    }
    track.a2_category = plan.category;
    track.states.resize(n);
    std::vector<scene::RawState> truth(n);
    for (int k = 0; k < n; ++k) {
      if (!plan.valid[k]) continue;
      truth[k] = TruthState(plan.agent, k);
      track.states[k] = Observe(plan.agent, truth[k], k, type, sensor);
    }
    result_.scene.tracks.push_back(std::move(track));
    result_.truth.push_back(std::move(truth));
  }
  result_.scene.ego_track_index = ego_plan_;
  result_.scene.focal_track_index = focal_plan_;
  for (const auto& [plan, difficulty] : targets_) {
    result_.scene.tracks_to_predict.push_back({plan, difficulty});
  }
  for (int plan : interesting_) {
    result_.scene.objects_of_interest.push_back(result_.scene.tracks[plan].numeric_id);
  }
}

void SceneAssembler::FillA2Header(Rng& rng) {
  static constexpr std::array<const char*, 6> kCities = {
      "austin", "dearborn", "miami", "pittsburgh", "palo-alto", "washington-dc"};
  scene::RawScene& s = result_.scene;
  s.dataset = scene::DatasetId::kArgoverse2;
  s.scenario_id = A2ScenarioId(rng);
  s.map_name = kCities[rng.UniformInt(0, static_cast<int>(kCities.size()) - 1)];
  const int n = config_.num_steps;
  // GPS-epoch nanoseconds, whole microseconds as in the files.
  const double start = 3.15966e17 + 1000.0 * rng.UniformInt(0, 2'000'000'000);
  const double end = start + (n - 1) * config_.dt * 1e9;
  s.a2.start_timestamp_ns = start;
  s.a2.end_timestamp_ns = end;
  s.a2.map_id = static_cast<uint64_t>(rng.UniformInt(10'000, 99'999));
  s.timestamps_seconds = argoverse2::A2TimestampsSeconds(start, end, n);
  s.current_step = config_.current_step;
}

void SceneAssembler::FillWoHeader(Rng& rng) {
  scene::RawScene& s = result_.scene;
  s.dataset = scene::DatasetId::kWaymo;
  s.scenario_id = absl::StrFormat("%016x", rng.Next());
  for (int k = 0; k < config_.num_steps; ++k) s.timestamps_seconds.push_back(k / 10.0);
  s.current_step = config_.current_step;
  s.dynamic_map_states =
      WoSignalStates(network_, map_, traffic_.signals, frame_, config_.num_steps, config_.dt);
}

absl::StatusOr<std::optional<SceneWithTruth>> SceneAssembler::Assemble() {
  Simulate();
  ComputeVisibility();
  Rng labels = StreamRng(kLabelStream);
  if (!(a2_ ? PlanA2Tracks(labels) : PlanWoTracks(labels))) return std::nullopt;
  if (a2_) {
    FillA2Header(labels);
  } else {
    FillWoHeader(labels);
  }
  FillTracks(labels);
  result_.scene.map = std::move(map_.map);
  if (absl::Status status = scene::ValidateRawScene(result_.scene); !status.ok()) {
    return absl::InternalError(
        absl::StrCat("synthetic scene is invalid: ", std::string(status.message())));
  }
  return std::optional<SceneWithTruth>(std::move(result_));
}

}  // namespace

absl::StatusOr<SceneWithTruth> GenerateSceneWithTruth(const SyntheticOptions& options,
                                                      int64_t index) {
  if (index < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("synthetic scene index must be >= 0, got ", index));
  }
  const SyntheticNoise noise = options.noise.value_or(DefaultNoise(options.domain));
  if (absl::Status status = CheckNoise(noise); !status.ok()) return status;
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    absl::StatusOr<std::optional<SceneWithTruth>> scene =
        SceneAssembler(options, noise, index, attempt).Assemble();
    if (!scene.ok()) return scene.status();
    if (scene->has_value()) return std::move(**scene);
  }
  return absl::InternalError(absl::StrCat("no valid synthetic ", DomainName(options.domain),
                                          " layout for scene index ", index, " after ",
                                          kMaxAttempts, " attempts"));
}

absl::StatusOr<scene::RawScene> GenerateScene(const SyntheticOptions& options, int64_t index) {
  absl::StatusOr<SceneWithTruth> scene = GenerateSceneWithTruth(options, index);
  if (!scene.ok()) return scene.status();
  return std::move(scene->scene);
}

}  // namespace trajbench::synthetic
