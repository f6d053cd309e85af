// Remote-evaluation throughput on loopback: an in-process BenchmarkServer over a synthetic
// marginal suite (A2 ID, WO OoD, kScenes each, 41 future steps) and a constant-velocity client in
// the same process answering through the RemoteEvaluate stream: the trivial client (reads the
// target agents' last state from the message) and the client library of `trajbench remote-eval`
// (decodes and checks every scene). Every scene is read from the cache, encoded, sent, answered,
// sent back, validated and scored; each iteration is one whole submission ending with the stored
// result. Argument: the client's max_in_flight (= the server's eval threads).
// Reports scenes/s over wall time (target >= 1,000 on loopback) and the CPU milliseconds per scene
// of the whole process (server and client), which do not depend on other load on the machine.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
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

double ProcessCpuSeconds() {
  timespec now{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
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

// A server on loopback over the bench suite with a fresh database, and a token for it.
struct BenchServer {
  std::unique_ptr<rpc::BenchmarkServer> server;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub;
  std::string token;
  std::string error;  // non-empty: starting failed
};

BenchServer StartServer(const std::string& db_name) {
  BenchServer out;
  const BenchSuite& suite = Suite();
  if (suite.dir.empty()) {
    out.error = suite.error;
    return out;
  }
  const std::string db = absl::StrCat(suite.dir, "/", db_name);
  {
    absl::StatusOr<std::unique_ptr<store::Store>> store = store::Store::Open(db);
    if (!store.ok()) {
      out.error = std::string(store.status().message());
      return out;
    }
    absl::StatusOr<std::string> created = (*store)->CreateToken("bench", "bench", rpc::NowUnixMs());
    if (!created.ok()) {
      out.error = std::string(created.status().message());
      return out;
    }
    out.token = *created;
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
    out.error = std::string(server.status().message());
    return out;
  }
  out.server = *std::move(server);
  out.stub = trajbench::v1::Benchmark::NewStub(
      cli::OpenServerChannel(absl::StrCat("127.0.0.1:", out.server->port())));
  return out;
}

void ReportCounters(benchmark::State& state, int64_t scenes, double cpu_seconds) {
  state.counters["scenes"] = static_cast<double>(scenes);
  // Server and client together, every thread: the load-independent cost of one scene.
  state.counters["cpu_ms/scene"] =
      1e3 * cpu_seconds / static_cast<double>(std::max<int64_t>(1, state.iterations() * scenes));
  state.counters["scenes/s"] = benchmark::Counter(static_cast<double>(state.iterations() * scenes),
                                                  benchmark::Counter::kIsRate);
}

// The `trajbench remote-eval` client library (cli::RunRemoteEvaluation): every task decoded into
// the scene model and checked, the model called through the Predictor interface.
void BM_RemoteEvalClientLibrary(benchmark::State& state) {
  BenchServer bench = StartServer(absl::StrCat("library_", state.range(0), ".db"));
  if (!bench.error.empty()) {
    state.SkipWithError(bench.error.c_str());
    return;
  }
  ConstantVelocityClient model;
  cli::RemoteEvalSettings settings;
  settings.token = bench.token;
  settings.start.set_suite(kSuite);
  settings.start.set_name("bench");
  settings.start.set_max_in_flight(static_cast<int>(state.range(0)));
  settings.threads = 2;
  int64_t scenes = 0;
  const double cpu_before = ProcessCpuSeconds();
  for (auto _ : state) {
    const cli::RemoteEvalOutcome outcome = cli::RunRemoteEvaluation(*bench.stub, model, settings);
    if (!outcome.status.ok() || !outcome.result.has_value()) {
      state.SkipWithError(cli::GrpcStatusText(outcome.status).c_str());
      return;
    }
    scenes = outcome.tasks;
  }
  ReportCounters(state, scenes, ProcessCpuSeconds() - cpu_before);
  bench.server->Shutdown();
}

// The trivial client: answers each task on the reading thread straight from the message (the
// target agents' last position and velocity, constant velocity), decoding nothing else, so the
// figure is the server's.
void BM_RemoteEvalTrivialClient(benchmark::State& state) {
  BenchServer bench = StartServer(absl::StrCat("trivial_", state.range(0), ".db"));
  if (!bench.error.empty()) {
    state.SkipWithError(bench.error.c_str());
    return;
  }
  int64_t scenes = 0;
  const double cpu_before = ProcessCpuSeconds();
  for (auto _ : state) {
    grpc::ClientContext context;
    cli::AddBearerToken(context, bench.token);
    auto stream = bench.stub->RemoteEvaluate(&context);
    trajbench::v1::RemoteClientMessage start;
    start.mutable_start()->set_suite(kSuite);
    start.mutable_start()->set_name("bench-trivial");
    start.mutable_start()->set_max_in_flight(static_cast<int>(state.range(0)));
    stream->Write(start);
    trajbench::v1::RemoteServerMessage message;
    trajbench::v1::RemoteClientMessage answer;
    int64_t tasks = 0;
    bool finished = false;
    while (stream->Read(&message)) {
      if (message.has_result()) {
        finished = true;
        break;
      }
      if (!message.has_task()) continue;
      ++tasks;
      const trajbench::v1::SceneTask& task = message.task();
      const trajbench::v1::SceneInput& scene = task.scene();
      const trajbench::v1::PredictRequest& request = task.request();
      trajbench::v1::ScenePrediction& prediction = *answer.mutable_prediction();
      prediction.set_sequence(task.sequence());
      trajbench::v1::Prediction& values = *prediction.mutable_prediction();
      values.Clear();
      values.set_num_modes(1);
      values.set_num_steps(request.horizon_steps());
      values.add_probabilities(1.0);
      const int last = scene.num_history_steps() - 1;
      for (const int agent : request.output_agents()) {
        values.add_agents(agent);
        const trajbench::v1::AgentHistory& history = scene.agents(agent);
        const double x = history.positions(2 * last);
        const double y = history.positions(2 * last + 1);
        const double vx = history.velocities(2 * last);
        const double vy = history.velocities(2 * last + 1);
        for (int step = 1; step <= request.horizon_steps(); ++step) {
          const double t = step * request.dt();
          values.add_values(x + vx * t);
          values.add_values(y + vy * t);
          values.add_values(history.headings(last));
        }
      }
      stream->Write(answer);
    }
    stream->WritesDone();
    while (stream->Read(&message)) {
    }
    const grpc::Status status = stream->Finish();
    if (!finished || !status.ok()) {
      state.SkipWithError(cli::GrpcStatusText(status).c_str());
      return;
    }
    scenes = tasks;
  }
  ReportCounters(state, scenes, ProcessCpuSeconds() - cpu_before);
  bench.server->Shutdown();
}

BENCHMARK(BM_RemoteEvalTrivialClient)
    ->ArgNames({"max_in_flight"})
    ->Arg(4)
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_RemoteEvalClientLibrary)
    ->ArgNames({"max_in_flight"})
    ->Arg(16)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace trajbench
