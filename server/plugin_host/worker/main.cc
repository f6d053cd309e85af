// trajbench-plugin-worker: runs one plugin instance in a sandboxed process for the plugin host
// (server/plugin_host/worker_process.h). Started by the host with --parent-pid=<host pid> and
// --socket-fd=3; dies with the host (PR_SET_PDEATHSIG SIGKILL, and a getppid check for a host that
// died before that was set). It raises its own oom_score_adj to 1000 (the kernel's OOM killer picks
// a worker before its host), applies the resource limits (sandbox.h), loads the plugin, creates and
// describes it, applies the file limit and the seccomp filter, answers the InitMessage, then serves
// PredictMessages until the socket closes.
#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "server/plugin_host/plugin_call.h"
#include "server/plugin_host/plugin_library.h"
#include "server/plugin_host/sandbox.h"
#include "server/plugin_host/scene_view.h"
#include "server/plugin_host/shared_memory.h"
#include "server/plugin_host/worker_protocol.h"
#include "trajbench/plugin.h"

namespace trajbench::plugin_host {
namespace {

constexpr int64_t kMaxCount = kMaxRequestCount;

std::optional<int64_t> Flag(int argc, char** argv, std::string_view name) {
  for (int i = 1; i < argc; ++i) {
    std::string_view arg(argv[i]);
    if (arg.substr(0, name.size()) == name) {
      const std::string digits(arg.substr(name.size()));
      char* end = nullptr;
      const long long value = std::strtoll(digits.c_str(), &end, 10);
      if (!digits.empty() && *end == '\0') return value;
    }
  }
  return std::nullopt;
}

// Best effort: a kernel without the file leaves the default score.
void PreferForOomKill() {
  const int fd = open("/proc/self/oom_score_adj", O_WRONLY | O_CLOEXEC);
  if (fd < 0) return;
  const char kScore[] = "1000";
  if (write(fd, kScore, sizeof(kScore) - 1) < 0)
    std::perror("trajbench-plugin-worker: oom_score_adj");
  close(fd);
}

absl::Status SendInitError(int socket, const absl::Status& status) {
  InitReply reply;
  reply.status_code = static_cast<int32_t>(status.code());
  const std::string text(status.message().substr(0, kMaxMessageBytes / 2));
  reply.message_bytes = static_cast<uint32_t>(text.size());
  return SendMessage(socket, PackMessage(&reply, sizeof(reply), {text}));
}

absl::Status SendPredictReply(int socket, PredictReply reply, std::string_view text) {
  text = text.substr(0, kMaxMessageBytes / 2);
  reply.message_bytes = static_cast<uint32_t>(text.size());
  return SendMessage(socket, PackMessage(&reply, sizeof(reply), {text}));
}

// Checks the layout a PredictMessage claims against the mapped region.
absl::Status CheckLayout(const PredictMessage& m, const SharedMemory& memory) {
  if (memory.data() == nullptr) return absl::InternalError("no shared memory received");
  if (m.horizon_steps < 1 || m.horizon_steps > kMaxCount || m.num_modes < 1 ||
      m.num_modes > kMaxCount || m.num_output_agents < 1 || m.num_output_agents > kMaxCount) {
    return absl::InternalError("request sizes out of range");
  }
  // Bounded products: the byte count below cannot overflow.
  const uint64_t values = static_cast<uint64_t>(m.num_modes) * m.num_output_agents;
  if (values > kMaxCount || values * m.horizon_steps > kMaxRequestValues) {
    return absl::InternalError("request sizes out of range");
  }
  const uint64_t doubles = values * m.horizon_steps * 3 + m.num_modes;
  if (m.agents_offset > m.output_offset || m.output_offset > memory.size()) {
    return absl::InternalError("request layout outside the shared memory");
  }
  const uint64_t end = m.output_offset + doubles * sizeof(double);
  if (m.scene_bytes > m.agents_offset || m.agents_offset % 8 != 0 || m.output_offset % 8 != 0 ||
      m.agents_offset + static_cast<uint64_t>(m.num_output_agents) * 4 > m.output_offset ||
      end > memory.size()) {
    return absl::InternalError("request layout outside the shared memory");
  }
  return absl::OkStatus();
}

int Serve(int socket, PluginInstance& instance) {
  SharedMemory memory;
  std::string bytes;
  while (true) {
    int fd = -1;
    if (!ReceiveMessage(socket, &bytes, &fd).ok() || bytes.empty()) return 0;
    PredictMessage m;
    std::vector<std::string_view> tails;
    if (!UnpackMessage(bytes, &m, sizeof(m), {}, &tails).ok() || m.type != MessageType::kPredict) {
      return 2;
    }
    PredictReply reply;
    reply.sequence = m.sequence;
    if (fd >= 0) {
      absl::StatusOr<SharedMemory> mapped = SharedMemory::Map(fd, m.shm_bytes);
      if (!mapped.ok()) {
        reply.host_error = static_cast<int32_t>(mapped.status().code());
        if (!SendPredictReply(socket, reply, std::string(mapped.status().message())).ok()) return 2;
        continue;
      }
      memory = std::move(*mapped);
    }
    trajbench_scene_input scene;
    absl::Status layout = CheckLayout(m, memory);
    if (layout.ok()) layout = ViewFlatScene({memory.data(), m.scene_bytes}, &scene);
    if (!layout.ok()) {
      reply.host_error = static_cast<int32_t>(absl::StatusCode::kInternal);
      if (!SendPredictReply(socket, reply, std::string(layout.message())).ok()) return 2;
      continue;
    }
    trajbench_predict_request request{};
    request.struct_size = sizeof(request);
    request.task = m.task;
    request.horizon_steps = m.horizon_steps;
    request.dt = m.dt;
    request.num_modes = m.num_modes;
    request.num_output_agents = m.num_output_agents;
    request.output_agents = reinterpret_cast<const int32_t*>(memory.data() + m.agents_offset);
    request.seed = m.seed;
    trajbench_prediction_buffer output{};
    output.struct_size = sizeof(output);
    output.mode_capacity = m.num_modes;
    output.agent_capacity = m.num_output_agents;
    output.step_capacity = m.horizon_steps;
    output.trajectories = reinterpret_cast<double*>(memory.data() + m.output_offset);
    output.probabilities = output.trajectories + static_cast<size_t>(m.num_modes) *
                                                     m.num_output_agents * m.horizon_steps * 3;
    const char* message = nullptr;
    reply.plugin_code =
        instance.api().predict(instance.handle(), &scene, &request, &output, &message);
    reply.num_modes = output.num_modes;
    reply.num_agents = output.num_agents;
    reply.num_steps = output.num_steps;
    const std::string_view text =
        reply.plugin_code != TRAJBENCH_OK && message != nullptr ? message : "";
    if (!SendPredictReply(socket, reply, text).ok()) return 2;
  }
}

int Run(int argc, char** argv) {
  const std::optional<int64_t> parent = Flag(argc, argv, "--parent-pid=");
  const std::optional<int64_t> socket_flag = Flag(argc, argv, "--socket-fd=");
  if (!parent || !socket_flag) {
    std::fprintf(stderr, "usage: trajbench-plugin-worker --parent-pid=N --socket-fd=N\n");
    return 64;
  }
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != static_cast<pid_t>(*parent)) return 65;
  const int socket = static_cast<int>(*socket_flag);
  close_range(static_cast<unsigned>(socket) + 1, ~0U, 0);
  PreferForOomKill();

  std::string bytes;
  if (!ReceiveMessage(socket, &bytes).ok() || bytes.empty()) return 2;
  InitMessage init;
  std::vector<std::string_view> tails;
  if (bytes.size() < sizeof(init)) return 2;
  std::memcpy(&init, bytes.data(), sizeof(init));
  if (!UnpackMessage(bytes, &init, sizeof(init), {init.path_bytes, init.config_bytes}, &tails)
           .ok() ||
      init.type != MessageType::kInit) {
    return 2;
  }
  const std::string path(tails[0]);
  const std::string config(tails[1]);
  if (absl::Status limits = ApplyWorkerLimits(init.address_space_bytes, init.cpu_seconds);
      !limits.ok()) {
    return SendInitError(socket, limits).ok() ? 1 : 2;
  }
  absl::StatusOr<std::shared_ptr<const PluginLibrary>> library = PluginLibrary::Open(path);
  if (!library.ok()) return SendInitError(socket, library.status()).ok() ? 1 : 2;
  absl::StatusOr<std::unique_ptr<PluginInstance>> instance =
      PluginInstance::Create(*library, config);
  if (!instance.ok()) return SendInitError(socket, instance.status()).ok() ? 1 : 2;
  absl::Status sandbox = ApplyFileLimit();
  if (sandbox.ok()) sandbox = InstallSeccompFilter();
  if (!sandbox.ok()) return SendInitError(socket, sandbox).ok() ? 1 : 2;

  const predictor::PredictorInfo& info = (*instance)->info();
  InitReply reply;
  reply.parameter_count = info.parameter_count;
  reply.supported_tasks = (info.marginal ? TRAJBENCH_TASK_MARGINAL : 0u) |
                          (info.joint ? TRAJBENCH_TASK_JOINT : 0u) |
                          (info.sim_agents ? TRAJBENCH_TASK_SIM_AGENTS : 0u);
  reply.num_modes = info.num_modes;
  reply.thread_safe = info.thread_safe ? 1 : 0;
  const std::string name = info.name.substr(0, 1024);
  const std::string version = info.version.substr(0, 1024);
  reply.name_bytes = static_cast<uint32_t>(name.size());
  reply.version_bytes = static_cast<uint32_t>(version.size());
  if (!SendMessage(socket, PackMessage(&reply, sizeof(reply), {name, version})).ok()) return 2;
  return Serve(socket, **instance);
}

}  // namespace
}  // namespace trajbench::plugin_host

int main(int argc, char** argv) { return trajbench::plugin_host::Run(argc, argv); }
