#include "datasets/analysis/trajectory_extraction.h"

#include <cmath>
#include <memory>
#include <random>

#include "absl/strings/str_cat.h"
#include "datasets/poly/rts_smoother.h"

namespace trajbench::analysis {
namespace {

// FNV-1a, a stable hash for seeding per track.
uint64_t Fnv1a(uint64_t hash, const std::string& text) {
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

bool BelongsToClass(AnalysisClass analysis_class, scene::AgentType type) {
  switch (analysis_class) {
    case AnalysisClass::kVehicle:
      return type == scene::AgentType::kVehicle;
    case AnalysisClass::kCyclist:
      return type == scene::AgentType::kCyclist;
    case AnalysisClass::kPedestrian:
      return type == scene::AgentType::kPedestrian;
    case AnalysisClass::kEgo:
      return false;
  }
  return false;
}

void CountVerdict(poly::OutlierReason reason, ExtractionCounts& counts) {
  switch (reason) {
    case poly::OutlierReason::kTiming:
      ++counts.timing;
      break;
    case poly::OutlierReason::kStatic:
      ++counts.static_tracks;
      break;
    case poly::OutlierReason::kRtsDeviation:
      ++counts.rts_deviation;
      break;
    case poly::OutlierReason::kRtsAcceleration:
      ++counts.rts_acceleration;
      break;
    case poly::OutlierReason::kNone:
      ++counts.kept;
      break;
  }
}

absl::Status ExtractTrack(const scene::RawScene& raw, int track_index,
                          const ExtractionOptions& options, Extraction& extraction) {
  const scene::RawTrack& track = raw.tracks[track_index];
  ExtractionCounts& counts = extraction.counts;
  ++counts.tracks;
  const int steps = static_cast<int>(track.states.size());
  int first = -1;
  int last = -1;
  for (int t = 0; t < steps; ++t) {
    if (!track.states[t].valid) continue;
    if (first < 0) first = t;
    last = t;
  }
  const int samples =
      static_cast<int>(std::lround(options.duration / options.filter.nominal_sampling_period)) + 1;
  if (first < 0 || last - first + 1 < samples) {
    ++counts.too_short;
    return absl::OkStatus();
  }
  ++counts.candidates;
  std::mt19937_64 rng(
      Fnv1a(Fnv1a(14695981039346656037ULL ^ options.seed, raw.scenario_id), track.native_id));
  std::uniform_int_distribution<int> start_distribution(first, last - samples + 1);
  const int start = start_distribution(rng);
  const int end = start + samples;
  const bool is_ego = options.analysis_class == AnalysisClass::kEgo;
  const scene::RawTrack* ego =
      raw.ego_track_index >= 0 ? &raw.tracks[raw.ego_track_index] : nullptr;
  for (int t = start; t < end; ++t) {
    if (!track.states[t].valid) {
      ++counts.out_of_view;
      return absl::OkStatus();
    }
  }
  if (!is_ego) {
    for (int t = start; t < end; ++t) {
      if (ego == nullptr || !ego->states[t].valid) {
        ++counts.no_ego_pose;
        return absl::OkStatus();
      }
    }
  }
  std::vector<Eigen::Vector2d> positions(steps);
  std::vector<Eigen::Vector2d> velocities(steps);
  for (int t = 0; t < steps; ++t) {
    positions[t] = Eigen::Vector2d(track.states[t].x, track.states[t].y);
    velocities[t] = Eigen::Vector2d(track.states[t].vx, track.states[t].vy);
  }
  // std::vector<bool> has no contiguous storage for a span.
  const auto valid = std::make_unique<bool[]>(steps);
  for (int t = 0; t < steps; ++t) valid[t] = track.states[t].valid;
  poly::RtsObservations observations;
  observations.timestamps = raw.timestamps_seconds;
  observations.positions = positions;
  observations.velocities = velocities;
  observations.valid = std::span<const bool>(valid.get(), steps);
  poly::OutlierAgent agent;
  agent.dataset = raw.dataset;
  agent.type = is_ego ? scene::AgentType::kVehicle : track.type;
  agent.is_ego = is_ego;
  // The static check is ours (see the header): poly's summed-path criterion is reduced to
  // zero-length segments, which also have zero displacement.
  poly::OutlierFilterOptions filter = options.filter;
  filter.static_max_length = 0.0;
  absl::StatusOr<poly::OutlierVerdict> verdict = poly::ClassifyTrajectory(
      observations, agent, static_cast<std::size_t>(start), options.duration, filter);
  if (!verdict.ok()) {
    return absl::Status(verdict.status().code(),
                        absl::StrCat("scene ", raw.scenario_id, " track ", track.native_id, ": ",
                                     std::string(verdict.status().message())));
  }
  if (verdict->reason != poly::OutlierReason::kTiming &&
      (positions[end - 1] - positions[start]).norm() <= options.filter.static_max_length) {
    verdict->reason = poly::OutlierReason::kStatic;
  }
  CountVerdict(verdict->reason, counts);
  if (verdict->reason != poly::OutlierReason::kNone) return absl::OkStatus();
  AnalysisTrajectory trajectory;
  for (int t = start; t < end; ++t) {
    trajectory.times.push_back(raw.timestamps_seconds[t]);
    trajectory.positions.push_back(positions[t]);
    if (!is_ego) {
      trajectory.ego_positions.emplace_back(ego->states[t].x, ego->states[t].y);
      trajectory.ego_headings.push_back(ego->states[t].heading);
    }
  }
  extraction.trajectories.push_back(std::move(trajectory));
  return absl::OkStatus();
}

}  // namespace

std::string AnalysisClassName(AnalysisClass analysis_class) {
  switch (analysis_class) {
    case AnalysisClass::kEgo:
      return "ego";
    case AnalysisClass::kVehicle:
      return "vehicle";
    case AnalysisClass::kCyclist:
      return "cyclist";
    case AnalysisClass::kPedestrian:
      return "pedestrian";
  }
  return "vehicle";
}

absl::StatusOr<AnalysisClass> ParseAnalysisClass(const std::string& name) {
  for (AnalysisClass c : {AnalysisClass::kEgo, AnalysisClass::kVehicle, AnalysisClass::kCyclist,
                          AnalysisClass::kPedestrian}) {
    if (AnalysisClassName(c) == name) return c;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown class '", name, "' (ego, vehicle, cyclist, pedestrian)"));
}

NoiseModelKind NoiseModelOf(AnalysisClass analysis_class) {
  return analysis_class == AnalysisClass::kEgo ? NoiseModelKind::kEgo : NoiseModelKind::kPolar;
}

absl::Status ExtractTrajectories(const scene::RawScene& raw, const ExtractionOptions& options,
                                 Extraction& extraction) {
  if (!(options.duration > 0) || !std::isfinite(options.duration)) {
    return absl::InvalidArgumentError(
        absl::StrCat("duration ", options.duration, " s must be finite and positive"));
  }
  const absl::Status valid = scene::ValidateRawScene(raw);
  if (!valid.ok()) return valid;
  if (options.analysis_class == AnalysisClass::kEgo) {
    if (raw.ego_track_index < 0) return absl::OkStatus();
    return ExtractTrack(raw, raw.ego_track_index, options, extraction);
  }
  for (int i = 0; i < static_cast<int>(raw.tracks.size()); ++i) {
    if (i == raw.ego_track_index || !BelongsToClass(options.analysis_class, raw.tracks[i].type)) {
      continue;
    }
    const absl::Status status = ExtractTrack(raw, i, options, extraction);
    if (!status.ok()) return status;
  }
  return absl::OkStatus();
}

}  // namespace trajbench::analysis
