// Test helpers for the service: a temporary directory with small straight-line scene caches
// (tests/unit/eval/eval_fixtures.h) and a server configuration of one marginal suite over them,
// a BenchmarkServer started on 127.0.0.1 port 0, a client stub, token creation, plugin uploads
// and watching a submission until it ends.
//
// The suite "toy-marginal": ID split kIdScenes straight-line scenes, OoD split kOodScenes, horizon
// eval::testing::kFuture steps, metrics minADE6 / minFDE6 / MR6, ranked by ood.minFDE6 ascending.
#ifndef TRAJBENCH_TESTS_UNIT_RPC_RPC_TEST_BENCH_H_
#define TRAJBENCH_TESTS_UNIT_RPC_RPC_TEST_BENCH_H_

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"
#include "server/rpc/server.h"
#include "server/store/store.h"
#include "tests/unit/eval/eval_fixtures.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc::testing {

inline constexpr int kIdScenes = 4;
inline constexpr int kOodScenes = 4;
inline constexpr char kSuite[] = "toy-marginal";

inline std::string PluginPath(const std::string& name) {
  return absl::StrCat(TRAJBENCH_PLUGIN_DIR, "/libtrajbench_", name, ".so");
}

inline std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

struct Bench {
  std::string dir;
  std::string id_cache;
  std::string ood_cache;
  std::string config_path;
  std::string db_path;
  std::string data_dir;
};

// Lanes 10 m apart so that no two scenes are alike; OoD scenes carry two agents each.
inline Bench MakeBench() {
  Bench bench;
  bench.dir = eval::testing::UniqueTempPath("bench");
  std::filesystem::remove_all(bench.dir);
  std::filesystem::create_directories(bench.dir);
  std::vector<scene::Scene> id;
  for (int i = 0; i < kIdScenes; ++i) {
    id.push_back(eval::testing::StraightScene(absl::StrCat("id-", i), 10.0 * i));
  }
  std::vector<scene::Scene> ood;
  for (int i = 0; i < kOodScenes; ++i) {
    ood.push_back(eval::testing::StraightScene(absl::StrCat("ood-", i), -10.0 * i, 2));
  }
  bench.id_cache =
      eval::testing::WriteCache(bench.dir + "/id.cache", homogenize::Task::kMarginal, id);
  bench.ood_cache =
      eval::testing::WriteCache(bench.dir + "/ood.cache", homogenize::Task::kMarginal, ood);
  nlohmann::json suite = {{"name", kSuite},
                          {"description", "straight lanes"},
                          {"task", "marginal"},
                          {"horizon_steps", eval::testing::kFuture},
                          {"id", {{"name", "toy-id"}, {"cache", "id.cache"}}},
                          {"ood", {{"name", "toy-ood"}, {"cache", "ood.cache"}}},
                          {"metric", "ood.minFDE6"},
                          {"order", "asc"},
                          {"metrics", {"minADE6", "minFDE6", "MR6"}},
                          {"threads", 1},
                          {"deadline_ms", 3000},
                          {"memory_limit_mb", 2048}};
  bench.config_path = bench.dir + "/server.json";
  std::ofstream(bench.config_path) << nlohmann::json({{"suites", {suite}}}).dump(2);
  bench.db_path = bench.dir + "/bench.db";
  bench.data_dir = bench.dir + "/data";
  return bench;
}

inline ServerOptions OptionsFor(const Bench& bench) {
  ServerOptions options;
  options.address = "127.0.0.1:0";
  options.db_path = bench.db_path;
  options.config_path = bench.config_path;
  options.data_dir = bench.data_dir;
  options.plugin_worker_path = TRAJBENCH_PLUGIN_WORKER_PATH;
  options.drain_timeout_ms = 5000;
  return options;
}

inline std::unique_ptr<BenchmarkServer> StartServer(const ServerOptions& options) {
  absl::StatusOr<std::unique_ptr<BenchmarkServer>> server = BenchmarkServer::Start(options);
  EXPECT_TRUE(server.ok()) << server.status();
  return server.ok() ? std::move(*server) : nullptr;
}

inline std::unique_ptr<trajbench::v1::Benchmark::Stub> Connect(int port) {
  return trajbench::v1::Benchmark::NewStub(
      grpc::CreateChannel(absl::StrCat("127.0.0.1:", port), grpc::InsecureChannelCredentials()));
}

inline std::string CreateToken(const std::string& db_path, const std::string& user,
                               const std::string& label = "test") {
  absl::StatusOr<std::unique_ptr<store::Store>> db = store::Store::Open(db_path);
  EXPECT_TRUE(db.ok()) << db.status();
  if (!db.ok()) return "";
  absl::StatusOr<std::string> token = (*db)->CreateToken(user, label, NowUnixMs());
  EXPECT_TRUE(token.ok()) << token.status();
  return token.ok() ? *token : "";
}

inline void Authorize(grpc::ClientContext& context, const std::string& token) {
  context.AddMetadata("authorization", absl::StrCat("Bearer ", token));
}

struct Upload {
  std::string bytes;
  trajbench::v1::SubmitPluginHeader header;
};

inline Upload UploadOf(const std::string& library, const std::string& config_json = "{}") {
  Upload upload;
  upload.bytes = ReadBytes(library);
  upload.header.set_suite(kSuite);
  upload.header.set_trained_on("toy-train");
  upload.header.set_config_json(config_json);
  upload.header.set_metadata_json(R"({"paper": "none"})");
  upload.header.set_file_name(std::filesystem::path(library).filename().string());
  upload.header.set_size_bytes(static_cast<int64_t>(upload.bytes.size()));
  upload.header.set_sha256(argoverse2::Sha256Hex(upload.bytes));
  return upload;
}

// Sends the header (unless `send_header` is false) then the bytes in 64 KiB chunks.
inline grpc::Status Submit(trajbench::v1::Benchmark::Stub& stub, const std::string& token,
                           const Upload& upload, trajbench::v1::SubmitPluginResponse& response,
                           bool send_header = true) {
  grpc::ClientContext context;
  if (!token.empty()) Authorize(context, token);
  auto writer = stub.SubmitPlugin(&context, &response);
  if (send_header) {
    trajbench::v1::SubmitPluginRequest header;
    *header.mutable_header() = upload.header;
    writer->Write(header);
  }
  constexpr size_t kChunk = 64 << 10;
  for (size_t at = 0; at < upload.bytes.size(); at += kChunk) {
    trajbench::v1::SubmitPluginRequest chunk;
    chunk.set_chunk(upload.bytes.substr(at, kChunk));
    if (!writer->Write(chunk)) break;
  }
  writer->WritesDone();
  return writer->Finish();
}

inline std::vector<trajbench::v1::SubmissionProgress> WatchToEnd(
    trajbench::v1::Benchmark::Stub& stub, int64_t id) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  trajbench::v1::WatchSubmissionRequest request;
  request.set_id(id);
  auto reader = stub.WatchSubmission(&context, request);
  std::vector<trajbench::v1::SubmissionProgress> messages;
  trajbench::v1::SubmissionProgress progress;
  while (reader->Read(&progress)) messages.push_back(progress);
  const grpc::Status status = reader->Finish();
  EXPECT_TRUE(status.ok()) << status.error_message();
  return messages;
}

inline trajbench::v1::Submission GetSubmission(trajbench::v1::Benchmark::Stub& stub, int64_t id,
                                               bool per_scene = false) {
  grpc::ClientContext context;
  trajbench::v1::GetSubmissionRequest request;
  request.set_id(id);
  request.set_per_scene(per_scene);
  trajbench::v1::Submission submission;
  const grpc::Status status = stub.GetSubmission(&context, request, &submission);
  EXPECT_TRUE(status.ok()) << status.error_message();
  return submission;
}

// The value of `metric` in `split` ("id" / "ood") of `submission`; NaN when absent.
inline double SplitMetric(const trajbench::v1::Submission& submission, const std::string& split,
                          const std::string& metric) {
  for (const trajbench::v1::SplitResult& result : submission.results()) {
    if (result.split() != split) continue;
    for (const trajbench::v1::MetricValue& value : result.metrics()) {
      if (value.name() == metric) return value.value();
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace trajbench::rpc::testing

#endif  // TRAJBENCH_TESTS_UNIT_RPC_RPC_TEST_BENCH_H_
