#include "clients/cli/synth_command.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <system_error>

#include "absl/status/statusor.h"
#include "clients/cli/analyze_noise_json.h"
#include "clients/cli/progress_bar.h"
#include "datasets/synthetic/dataset_writer.h"
#include "datasets/synthetic/domain.h"

namespace trajbench::cli {
namespace {

struct SynthRequest {
  std::string domain;
  int64_t scenes = 0;
  uint64_t seed = 1;
  std::string out;
  std::string noise;  // JSON text or file; empty: the domain's default noise
};

int RunSynth(const SynthRequest& request) {
  absl::StatusOr<synthetic::Domain> domain = synthetic::ParseDomain(request.domain);
  if (!domain.ok()) {
    std::cerr << "trajbench synth: " << domain.status().message() << "\n";
    return 2;
  }
  std::error_code error;
  if (std::filesystem::exists(request.out, error) &&
      !std::filesystem::is_empty(request.out, error)) {
    std::cerr << "trajbench synth: " << request.out
              << " is not empty; choose a new directory (old scenes would mix with new ones)\n";
    return 2;
  }
  synthetic::SyntheticOptions options;
  options.domain = *domain;
  options.seed = request.seed;
  if (!request.noise.empty()) {
    absl::StatusOr<synthetic::SyntheticNoise> noise =
        ParseNoiseJson(request.noise, synthetic::DefaultNoise(*domain));
    if (!noise.ok()) {
      std::cerr << "trajbench synth: " << noise.status().message() << "\n";
      return 2;
    }
    options.noise = *noise;
  }
  const auto start = std::chrono::steady_clock::now();
  ProgressBar bar("synth " + request.domain, request.scenes);
  const absl::Status status = synthetic::WriteSyntheticDataset(
      options, request.scenes, request.out, [&bar](int64_t done, int64_t) { bar.Update(done); });
  bar.Finish();
  if (!status.ok()) {
    std::cerr << "trajbench synth: " << status.message() << "\n";
    return 1;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json summary = {{"domain", request.domain},
                            {"scenes", request.scenes},
                            {"seed", request.seed},
                            {"out", request.out},
                            {"seconds", seconds}};
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace

void AddSynthCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<SynthRequest>();
  CLI::App* synth = app.add_subcommand(
      "synth", "Write a synthetic dataset in A2 or WO native format (deterministic in --seed)");
  synth->add_option("--domain", request->domain, "a2 or wo")
      ->required()
      ->check(CLI::IsMember({"a2", "wo"}));
  synth->add_option("--scenes", request->scenes, "Number of scenes")
      ->required()
      ->check(CLI::Range(int64_t{1}, int64_t{10'000'000}));
  synth->add_option("--seed", request->seed, "Random seed")->default_val(1);
  synth->add_option("--out", request->out, "Output directory")->required();
  synth->add_option("--noise", request->noise,
                    "Observation noise as JSON (or a JSON file): {\"ego\": {\"sigma_diag\", "
                    "\"sigma_cov\"}, \"non_ego\": {\"sigma_psi\", \"b0\", \"b1\", \"b2\", "
                    "\"sigma_c\"}}; missing fields keep the domain default");
  synth->callback([request, &exit_code] { exit_code = RunSynth(*request); });
}

}  // namespace trajbench::cli
