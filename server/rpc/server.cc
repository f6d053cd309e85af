#include "server/rpc/server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include <chrono>
#include <filesystem>
#include <system_error>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::rpc {
namespace {

constexpr auto kCallShutdownGrace = std::chrono::seconds(2);

void SetHealth(grpc::Server& server, bool serving) {
  grpc::HealthCheckServiceInterface* health = server.GetHealthCheckService();
  if (health != nullptr) health->SetServingStatus(serving);
}

}  // namespace

absl::StatusOr<std::unique_ptr<BenchmarkServer>> BenchmarkServer::Start(ServerOptions options) {
  std::unique_ptr<BenchmarkServer> server(new BenchmarkServer());
  server->options_ = std::move(options);
  const ServerOptions& opts = server->options_;
  if (opts.data_dir.empty()) return absl::InvalidArgumentError("data_dir: empty");
  std::error_code error;
  std::filesystem::create_directories(std::filesystem::path(opts.data_dir) / "plugins", error);
  if (error) {
    return absl::InternalError(
        absl::StrCat("creating the data directory ", opts.data_dir, ": ", error.message()));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(server->config_, suites::LoadServerConfig(opts.config_path));
  TRAJBENCH_ASSIGN_OR_RETURN(server->store_, store::Store::Open(opts.db_path));
  for (const suites::SuiteConfig& suite : server->config_.suites) {
    TRAJBENCH_RETURN_IF_ERROR(
        server->store_->UpsertSuite(suite.name, suites::SuiteConfigToJson(suite)));
  }
  TRAJBENCH_RETURN_IF_ERROR(server->store_->RecoverAfterRestart(NowUnixMs()).status());

  ServerState state;
  state.options = &server->options_;
  state.config = &server->config_;
  state.store = server->store_.get();
  state.progress = &server->progress_;
  state.stopping = &server->stopping_;
  server->scheduler_ = std::make_unique<PluginScheduler>(state);
  server->service_ = std::make_unique<BenchmarkService>(state, server->scheduler_.get());

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  builder.SetMaxReceiveMessageSize(opts.max_message_bytes);
  builder.SetMaxSendMessageSize(opts.max_message_bytes);
  int selected_port = 0;
  builder.AddListeningPort(opts.address, grpc::InsecureServerCredentials(), &selected_port);
  builder.RegisterService(server->service_.get());
  server->server_ = builder.BuildAndStart();
  if (server->server_ == nullptr || selected_port == 0) {
    server->server_.reset();
    return absl::UnavailableError(absl::StrCat("cannot listen on ", opts.address));
  }
  server->port_ = selected_port;
  server->scheduler_->Start();
  SetHealth(*server->server_, true);
  return server;
}

BenchmarkServer::~BenchmarkServer() { Shutdown(); }

void BenchmarkServer::Shutdown() {
  std::lock_guard<std::mutex> lock(shutdown_mutex_);
  if (shut_down_) return;
  shut_down_ = true;
  stopping_.store(true);
  if (server_ != nullptr) SetHealth(*server_, false);
  if (scheduler_ != nullptr) scheduler_->Stop(absl::Milliseconds(options_.drain_timeout_ms));
  if (server_ != nullptr) {
    server_->Shutdown(std::chrono::system_clock::now() + kCallShutdownGrace);
    server_->Wait();
  }
}

}  // namespace trajbench::rpc
