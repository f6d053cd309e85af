#include "clients/cli/score_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "clients/cli/progress_bar.h"

namespace trajbench::cli {
namespace {

// The Waymo Sim Agents result fields, in the order of metrics::SceneRealism.
constexpr const char* kSimAgentsFieldOrder[] = {
    "metametric",
    "kinematic_metrics",
    "interactive_metrics",
    "map_based_metrics",
    "linear_speed_likelihood",
    "linear_acceleration_likelihood",
    "angular_speed_likelihood",
    "angular_acceleration_likelihood",
    "distance_to_nearest_object_likelihood",
    "collision_indication_likelihood",
    "time_to_collision_likelihood",
    "distance_to_road_edge_likelihood",
    "offroad_indication_likelihood",
    "traffic_light_violation_likelihood",
    "min_average_displacement_error",
    "average_displacement_error",
    "simulated_collision_rate",
    "simulated_offroad_rate",
    "simulated_traffic_light_violation_rate",
};

struct ScoreRequest {
  std::vector<std::string> truth;
  std::vector<std::string> submission;
  std::string format;
  std::string config = "2025";
  std::string subset = "all";
  uint64_t seed = 0;
  int threads = 1;
  bool allow_missing = false;
  bool json = false;
};

// The metric keys of the result in table order.
std::vector<std::string> OrderedMetricKeys(const scoring::ScoreResult& result) {
  std::vector<std::string> keys;
  for (const char* key : kSimAgentsFieldOrder) {
    if (result.metrics.count(key) > 0) keys.push_back(key);
  }
  for (const auto& [key, value] : result.metrics) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
  }
  return keys;
}

// One progress bar per pipeline stage, replaced when the stage changes.
class StageProgressBars {
 public:
  void Update(const std::string& stage, int64_t done, int64_t total) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bar_ == nullptr || stage != stage_) {
      if (bar_ != nullptr) bar_->Finish();
      stage_ = stage;
      bar_ = std::make_unique<ProgressBar>(absl::StrCat("score: ", stage), total);
    }
    bar_->SetTotal(total);
    bar_->Update(done);
  }
  void Finish() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bar_ != nullptr) bar_->Finish();
  }

 private:
  std::mutex mutex_;
  std::string stage_;
  std::unique_ptr<ProgressBar> bar_;
};

int RunScoreCommand(const ScoreRequest& request) {
  scoring::ScoreOptions options;
  absl::StatusOr<scoring::ScoreFormat> format = scoring::ParseScoreFormat(request.format);
  absl::StatusOr<scoring::ScoreSubset> subset = scoring::ParseScoreSubset(request.subset);
  if (!format.ok() || !subset.ok()) {
    std::cerr << "trajbench score: "
              << (!format.ok() ? format.status().message() : subset.status().message()) << "\n";
    return 2;
  }
  options.format = *format;
  options.subset = *subset;
  options.truth_paths = request.truth;
  options.submission_paths = request.submission;
  options.config = request.config;
  options.subset_seed = request.seed;
  options.threads = request.threads;
  options.allow_missing = request.allow_missing;
  StageProgressBars bars;
  absl::StatusOr<scoring::ScoreResult> result =
      scoring::RunScore(options, [&bars](const std::string& stage, int64_t done, int64_t total) {
        bars.Update(stage, done, total);
      });
  bars.Finish();
  if (!result.ok()) {
    std::cerr << "trajbench score: " << result.status().message() << "\n";
    return 1;
  }
  if (result->missing_scenarios > 0) {
    std::cerr << "trajbench score: warning: " << result->missing_scenarios
              << " truth scenarios have no rollouts in the submission (--allow-missing)\n";
  }
  if (request.json) {
    std::cout << ScoreResultToJson(*result).dump(2) << "\n";
  } else {
    std::cout << FormatScoreTable(*result);
  }
  return 0;
}

}  // namespace

nlohmann::json ScoreResultToJson(const scoring::ScoreResult& result) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [key, value] : result.metrics) metrics[key] = value;
  nlohmann::json intervals = nlohmann::json::object();
  for (const auto& [key, interval] : result.intervals) {
    intervals[key] = {interval.first, interval.second};
  }
  return nlohmann::json{
      {"format", scoring::ScoreFormatName(result.format)},
      {"config", result.config},
      {"subset", scoring::ScoreSubsetName(result.subset)},
      {"scenarios", result.scenarios},
      {"truth_scenarios", result.truth_scenarios},
      {"subset_scenarios", result.subset_scenarios},
      {"missing_scenarios", result.missing_scenarios},
      {"skipped_scenarios", result.skipped_scenarios},
      {"dropped_scenarios", result.dropped_scenarios},
      {"seconds", result.seconds},
      {"metrics", metrics},
      {"intervals95", intervals},
      {"subset_ids", result.subset_ids},
  };
}

std::string FormatScoreTable(const scoring::ScoreResult& result) {
  std::vector<std::pair<std::string, std::string>> rows = {
      {"format", scoring::ScoreFormatName(result.format)},
      {"config", result.config},
      {"subset", scoring::ScoreSubsetName(result.subset)},
      {"scenarios", absl::StrCat(result.scenarios)},
      {"truth_scenarios", absl::StrCat(result.truth_scenarios)},
      {"missing_scenarios", absl::StrCat(result.missing_scenarios)},
  };
  for (const std::string& key : OrderedMetricKeys(result)) {
    std::string value = absl::StrFormat("%.6f", result.metrics.at(key));
    if (auto it = result.intervals.find(key); it != result.intervals.end()) {
      absl::StrAppend(&value,
                      absl::StrFormat("  [%.6f, %.6f]", it->second.first, it->second.second));
    }
    rows.emplace_back(key, value);
  }
  size_t width = 0;
  for (const auto& [key, value] : rows) width = std::max(width, key.size());
  std::string table;
  for (const auto& [key, value] : rows) {
    absl::StrAppend(&table, key, std::string(width + 2 - key.size(), ' '), value, "\n");
  }
  return table;
}

void AddScoreCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<ScoreRequest>();
  CLI::App* command =
      app.add_subcommand("score", "Score an official challenge submission against ground truth");
  command
      ->add_option(
          "--truth", request->truth,
          "WO scenario shards, A2 scenario directories, directories of them, or scene caches")
      ->required()
      ->expected(1, -1);
  command
      ->add_option("--submission", request->submission,
                   "Submission shards (*.binproto, *.binproto-N-of-M), archives (*.tar.gz) or "
                   "directories of them")
      ->required()
      ->expected(1, -1);
  command->add_option("--format", request->format, "waymo-sim-agents, waymo-motion or a2")
      ->required()
      ->check(CLI::IsMember({"waymo-sim-agents", "waymo-motion", "a2"}));
  command->add_option("--config", request->config, "Sim Agents realism config: 2023, 2024 or 2025")
      ->default_val("2025")
      ->check(CLI::IsMember({"2023", "2024", "2025"}));
  command->add_option("--subset", request->subset, "all, r20p (random 20 %) or c500")
      ->default_val("all")
      ->check(CLI::IsMember({"all", "r20p", "c500"}));
  command->add_option("--seed", request->seed, "Seed of the r20p sample")->default_val(0);
  command->add_option("--threads", request->threads, "Worker threads")
      ->default_val(1)
      ->check(CLI::Range(1, 256));
  command->add_flag("--allow-missing", request->allow_missing,
                    "Score a submission that lacks some truth scenarios (reported) instead of "
                    "failing");
  command->add_flag("--json", request->json, "Print the result as one JSON object");
  command->callback([request, &exit_code] { exit_code = RunScoreCommand(*request); });
}

}  // namespace trajbench::cli
