// Remote-evaluation throughput on loopback: an in-process BenchmarkServer over a synthetic
// marginal suite (A2 ID, WO OoD, kScenes each, 41 future steps) and a trivial C++ client
// (constant velocity from the decoded SceneInput) answering through the RemoteEvaluate stream.
// Every scene is encoded, sent, decoded, predicted, sent back, validated and scored; the run ends
// with the stored result. Argument: the client's max_in_flight (= the server's eval threads).
// Reports scenes/s over wall time (target >= 1,000 on loopback).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "absl/strings/str_cat.h"
#include "clients/cli/import_pipeline.h"
#include "clients/cli/remote_eval_client.h"
#include "clients/cli/server_channel.h"
#include "datasets/synthetic/dataset_writer.h"
#include "server/rpc/server.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench {
namespace {

constexpr int kScenes = 200;
constexpr int kHorizon = 41;
constexpr char kSuite[] = "bench-marginal";

// The suite's directory, written once per process (an error is kept when making it failed).
struct BenchSuite {
  std::string dir;
  std::string error;
};

absl::Status MakeCache(synthetic::Domain domain, scene::DatasetId dataset,
                       const std::filesystem::path& dir, const std::string& name) {
  synthetic::SyntheticOptions synth;
  synth.domain = domain;
  synth.seed = 5;
  const std::string raw = (dir / ("raw_" + name)).string();
  if (absl::Status written = synthetic::WriteSyntheticDataset(synth, kScenes, raw); !written.ok()) {
    return written;
  }
  cli::ImportOptions import;
  import.dataset = dataset;
  import.raw_paths = {raw};
  import.homogenize.task = homogenize::Task::kMarginal;
  import.homogenize.horizon_steps = kHorizon;
  import.threads = 2;
  import.out = (dir / (name + ".cache")).string();
  absl::StatusOr<cli::ImportSummary> imported = cli::RunImport(import);
  return imported.ok() ? absl::OkStatus() : imported.status();
}

const BenchSuite& Suite() {
  static const BenchSuite* const suite = [] {
    auto* made = new BenchSuite;
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("trajbench_remote_eval_bench_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    for (const absl::Status& status :
         {MakeCache(synthetic::Domain::kA2, scene::DatasetId::kArgoverse2, dir, "a2"),
          MakeCache(synthetic::Domain::kWo, scene::DatasetId::kWaymo, dir, "wo")}) {
      if (!status.ok()) {
        made->error = std::string(status.message());
        return made;
      }
    }
    std::ofstream(dir / "suites.json") << absl::StrCat(
        R"({"suites": [{"name": ")", kSuite, R"(", "task": "marginal", "horizon_steps": )",
        kHorizon,
        R"(, "id": {"name": "a2-val", "cache": "a2.cache"}, "ood": {"name": "wo-val", "cache": "wo.cache"},)",
        R"( "metric": "ood.minFDE6", "order": "asc", "metrics": ["minADE6", "minFDE6", "MR6"]}]})");
    made->dir = dir.string();
    return made;
  }();
  return *suite;
}

// Constant velocity from the last history step: x(t) = x0 + v t, heading held.
class ConstantVelocityClient : public predictor::Predictor {
 public:
  ConstantVelocityClient() {
    info_.name = "bench-constant-velocity";
    info_.marginal = true;
    info_.thread_safe = true;
    info_.isolation = "inprocess";
  }
  const predictor::PredictorInfo& info() const override { return info_; }
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override {
    metrics::Prediction prediction;
    prediction.agents = request.output_agents;
    prediction.num_modes = 1;
    prediction.num_steps = request.horizon_steps;
    prediction.probabilities = {1.0};
    prediction.values.resize(request.output_agents.size() *
                             static_cast<size_t>(request.horizon_steps) *
                             metrics::kPredictionChannels);
    for (size_t slot = 0; slot < request.output_agents.size(); ++slot) {
      const scene::AgentHistory& agent =
          input.agents[static_cast<size_t>(request.output_agents[slot])];
      const int last = input.num_history_steps - 1;
      for (int step = 0; step < request.horizon_steps; ++step) {
        const double t = (step + 1) * request.dt;
        const size_t at = prediction.Index(0, static_cast<int>(slot), step);
        prediction.values[at] = agent.positions(last, 0) + agent.velocities(last, 0) * t;
        prediction.values[at + 1] = agent.positions(last, 1) + agent.velocities(last, 1) * t;
        prediction.values[at + 2] = agent.headings(last);
      }
    }
    return prediction;
  }

 private:
  predictor::PredictorInfo info_;
};

void BM_RemoteEvalConstantVelocity(benchmark::State& state) {
  const BenchSuite& suite = Suite();
  if (suite.dir.empty()) {
    state.SkipWithError(suite.error.c_str());
    return;
  }
  const std::string db = absl::StrCat(suite.dir, "/server_", state.range(0), ".db");
  std::string token;
  {
    absl::StatusOr<std::unique_ptr<store::Store>> store = store::Store::Open(db);
    if (!store.ok()) {
      state.SkipWithError(std::string(store.status().message()).c_str());
      return;
    }
    absl::StatusOr<std::string> created = (*store)->CreateToken("bench", "bench", rpc::NowUnixMs());
    if (!created.ok()) {
      state.SkipWithError(std::string(created.status().message()).c_str());
      return;
    }
    token = *created;
  }
  rpc::ServerOptions options;
  options.config_path = suite.dir + "/suites.json";
  options.db_path = db;
  options.data_dir = suite.dir + "/data";
  options.limits.max_per_day = 1 << 20;
  options.limits.max_concurrent = 4;
  absl::StatusOr<std::unique_ptr<rpc::BenchmarkServer>> server =
      rpc::BenchmarkServer::Start(options);
  if (!server.ok()) {
    state.SkipWithError(std::string(server.status().message()).c_str());
    return;
  }
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub = trajbench::v1::Benchmark::NewStub(
      cli::OpenServerChannel(absl::StrCat("127.0.0.1:", (*server)->port())));
  ConstantVelocityClient model;
  cli::RemoteEvalSettings settings;
  settings.token = token;
  settings.start.set_suite(kSuite);
  settings.start.set_name("bench");
  settings.start.set_max_in_flight(static_cast<int>(state.range(0)));
  settings.threads = 2;
  int64_t scenes = 0;
  for (auto _ : state) {
    const cli::RemoteEvalOutcome outcome = cli::RunRemoteEvaluation(*stub, model, settings);
    if (!outcome.status.ok() || !outcome.result.has_value()) {
      state.SkipWithError(cli::GrpcStatusText(outcome.status).c_str());
      return;
    }
    scenes = outcome.tasks;
  }
  state.counters["scenes"] = static_cast<double>(scenes);
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations() * scenes),
                                                  benchmark::Counter::kIsRate);
  (*server)->Shutdown();
}
BENCHMARK(BM_RemoteEvalConstantVelocity)
    ->ArgNames({"max_in_flight"})
    ->Arg(4)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace trajbench
