#include "server/plugin_host/worker_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/plugin_host/plugin_call.h"
#include "server/plugin_host/scene_view.h"
#include "server/plugin_host/worker_protocol.h"
#include "trajbench/plugin.h"

extern char** environ;

namespace trajbench::plugin_host {
namespace {

constexpr int kWorkerSocketFd = 3;
constexpr size_t kMaxInfoTextBytes = 1024;

uint64_t AlignUp(uint64_t n) { return (n + 7) & ~uint64_t{7}; }

std::string SignalName(int signal) {
  const char* abbrev = sigabbrev_np(signal);
  return abbrev != nullptr ? absl::StrCat("SIG", abbrev) : absl::StrCat("signal ", signal);
}

// posix_spawn of the worker with its socket as fd 3, in its own session, with an empty signal
// mask and default signal actions; the pid or -errno.
pid_t SpawnWorker(const std::string& path, int child_socket) {
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return -ENOMEM;
  posix_spawnattr_t attributes;
  if (posix_spawnattr_init(&attributes) != 0) {
    posix_spawn_file_actions_destroy(&actions);
    return -ENOMEM;
  }
  posix_spawn_file_actions_adddup2(&actions, child_socket, kWorkerSocketFd);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, 2, 1);
  sigset_t no_signals;
  sigemptyset(&no_signals);
  sigset_t all_signals;
  sigfillset(&all_signals);
  posix_spawnattr_setsigmask(&attributes, &no_signals);
  posix_spawnattr_setsigdefault(&attributes, &all_signals);
  posix_spawnattr_setflags(&attributes,
                           POSIX_SPAWN_SETSID | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const std::string parent = absl::StrCat("--parent-pid=", getpid());
  const std::string socket = absl::StrCat("--socket-fd=", kWorkerSocketFd);
  char* argv[] = {const_cast<char*>(path.c_str()), const_cast<char*>(parent.c_str()),
                  const_cast<char*>(socket.c_str()), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, &attributes, argv, environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -rc;
}

// A refusal code from the worker, limited to what a plugin's load can mean.
absl::StatusCode InitRefusalCode(int32_t code) {
  switch (static_cast<absl::StatusCode>(code)) {
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kNotFound:
    case absl::StatusCode::kFailedPrecondition:
    case absl::StatusCode::kResourceExhausted:
    case absl::StatusCode::kUnimplemented:
      return static_cast<absl::StatusCode>(code);
    default:
      return absl::StatusCode::kInternal;
  }
}

// A worker-side failure code (host_error), limited to what the worker can report.
absl::StatusCode HostErrorCode(int32_t code) {
  return static_cast<absl::StatusCode>(code) == absl::StatusCode::kResourceExhausted
             ? absl::StatusCode::kResourceExhausted
             : absl::StatusCode::kInternal;
}

// The rules of PluginInstance::Create, applied to what the worker reports.
absl::Status CheckInfo(const std::string& label, const InitReply& reply,
                       const std::vector<std::string_view>& tails) {
  constexpr uint32_t kAllTasks =
      TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT | TRAJBENCH_TASK_SIM_AGENTS;
  if ((reply.supported_tasks & kAllTasks) == 0) {
    return absl::FailedPreconditionError(
        absl::StrCat(label, ": describe reports no supported task"));
  }
  if (reply.num_modes < 1) {
    return absl::FailedPreconditionError(
        absl::StrCat(label, ": describe reports ", reply.num_modes, " modes"));
  }
  if (tails[0].size() > kMaxInfoTextBytes || tails[1].size() > kMaxInfoTextBytes) {
    return absl::FailedPreconditionError(
        absl::StrCat(label, ": name or version longer than ", kMaxInfoTextBytes, " bytes"));
  }
  return absl::OkStatus();
}

// utime + stime of `pid` in whole seconds, rounded up.
absl::StatusOr<rlim_t> CpuSecondsUsed(pid_t pid) {
  std::ifstream file(absl::StrCat("/proc/", pid, "/stat"));
  std::string stat((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const size_t name_end = stat.rfind(')');
  if (name_end == std::string::npos) {
    return absl::InternalError(absl::StrCat("cannot read /proc/", pid, "/stat"));
  }
  // After "pid (comm)": field 3 (state) ... field 14 (utime), field 15 (stime).
  std::istringstream fields(stat.substr(name_end + 1));
  std::string field;
  unsigned long long utime = 0;
  unsigned long long stime = 0;
  for (int index = 3; index <= 13 && fields >> field; ++index) {
  }
  if (!(fields >> utime >> stime)) {
    return absl::InternalError(absl::StrCat("cannot parse /proc/", pid, "/stat"));
  }
  const long ticks = sysconf(_SC_CLK_TCK);
  const unsigned long long per_second = ticks > 0 ? static_cast<unsigned long long>(ticks) : 100;
  return static_cast<rlim_t>((utime + stime + per_second - 1) / per_second);
}

}  // namespace

absl::StatusOr<std::unique_ptr<WorkerProcess>> WorkerProcess::Start(
    const WorkerConfig& config, SpawnThread& spawner, absl::Duration startup_timeout) {
  const std::string label = absl::StrCat("plugin '", config.library_path, "'");
  if (sizeof(InitMessage) + config.library_path.size() + config.config_json.size() >
      kMaxMessageBytes) {
    return absl::InvalidArgumentError(absl::StrCat(
        label, ": config_json of ", config.config_json.size(), " bytes is too long (at most ",
        kMaxMessageBytes - sizeof(InitMessage) - config.library_path.size(), " bytes)"));
  }
  int sockets[2];
  if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sockets) != 0) {
    return absl::InternalError(absl::StrCat(label, ": socketpair: ", std::strerror(errno)));
  }
  // The host's end only: each end of a socketpair is its own open file.
  if (fcntl(sockets[0], F_SETFL, fcntl(sockets[0], F_GETFL) | O_NONBLOCK) != 0) {
    const int error = errno;
    close(sockets[0]);
    close(sockets[1]);
    return absl::InternalError(absl::StrCat(label, ": O_NONBLOCK: ", std::strerror(error)));
  }
  // adddup2 onto the same number would keep close-on-exec set: keep the child's end off fd 3.
  if (sockets[1] == kWorkerSocketFd) {
    const int moved = fcntl(sockets[1], F_DUPFD_CLOEXEC, kWorkerSocketFd + 1);
    close(sockets[1]);
    sockets[1] = moved;
  }
  pid_t pid = -1;
  spawner.Run([&] { pid = SpawnWorker(config.worker_path, sockets[1]); });
  close(sockets[1]);
  if (pid <= 0) {
    close(sockets[0]);
    return absl::InternalError(absl::StrCat(label, ": cannot start worker '", config.worker_path,
                                            "': ", std::strerror(-pid)));
  }
  std::unique_ptr<WorkerProcess> worker(new WorkerProcess(pid, sockets[0]));
  worker->cpu_seconds_ = config.cpu_seconds;

  const MonotonicTime give_up = MonotonicDeadline(startup_timeout);
  InitMessage init;
  init.path_bytes = static_cast<uint32_t>(config.library_path.size());
  init.config_bytes = static_cast<uint32_t>(config.config_json.size());
  init.address_space_bytes = config.address_space_bytes;
  init.cpu_seconds = config.cpu_seconds;
  const std::string message =
      PackMessage(&init, sizeof(init), {config.library_path, config.config_json});
  std::string reply_bytes;
  absl::Status exchanged = SendMessage(worker->socket_, message, -1, give_up);
  if (exchanged.ok()) exchanged = ReceiveMessage(worker->socket_, &reply_bytes, nullptr, give_up);
  if (absl::IsDeadlineExceeded(exchanged)) {
    worker->Reap(label, true).IgnoreError();
    return absl::DeadlineExceededError(absl::StrCat(label, ": worker did not start within ",
                                                    absl::FormatDuration(startup_timeout)));
  }
  if (absl::IsUnavailable(exchanged) || (exchanged.ok() && reply_bytes.empty())) {
    return worker->Reap(label, false);
  }
  if (!exchanged.ok()) return worker->ProtocolViolation(label, std::string(exchanged.message()));
  InitReply reply;
  std::vector<std::string_view> tails;
  absl::Status unpacked = absl::InternalError("short reply");
  if (reply_bytes.size() >= sizeof(reply)) {
    std::memcpy(&reply, reply_bytes.data(), sizeof(reply));
    unpacked = UnpackMessage(reply_bytes, &reply, sizeof(reply),
                             {reply.name_bytes, reply.version_bytes, reply.message_bytes}, &tails);
  }
  if (unpacked.ok() && reply.type != MessageType::kInitReply) {
    unpacked = absl::InternalError("wrong message type");
  }
  if (!unpacked.ok()) {
    return worker->ProtocolViolation(label, absl::StrCat("bad init reply: ", unpacked.message()));
  }
  if (reply.status_code != 0) {
    worker->Reap(label, true).IgnoreError();
    return absl::Status(InitRefusalCode(reply.status_code), std::string(tails[2]));
  }
  if (absl::Status info = CheckInfo(label, reply, tails); !info.ok()) {
    worker->Reap(label, true).IgnoreError();
    return info;
  }
  predictor::PredictorInfo& info = worker->info_;
  info.name = std::string(tails[0]);
  info.version = std::string(tails[1]);
  info.parameter_count = reply.parameter_count;
  info.marginal = (reply.supported_tasks & TRAJBENCH_TASK_MARGINAL) != 0;
  info.joint = (reply.supported_tasks & TRAJBENCH_TASK_JOINT) != 0;
  info.sim_agents = (reply.supported_tasks & TRAJBENCH_TASK_SIM_AGENTS) != 0;
  info.num_modes = reply.num_modes;
  info.thread_safe = reply.thread_safe != 0;
  info.isolation = "process";
  return worker;
}

WorkerProcess::~WorkerProcess() {
  if (pid_ > 0) Reap("worker", true).IgnoreError();
  if (socket_ >= 0) close(socket_);
}

absl::Status WorkerProcess::Reap(const std::string& label, bool kill_first) {
  bool killed_by_us = false;
  bool lingered = false;
  if (kill_first) {
    kill(pid_, SIGKILL);
    killed_by_us = true;
  }
  int status = 0;
  const MonotonicTime give_up = MonotonicDeadline(absl::Seconds(2));
  while (true) {
    const pid_t done = waitpid(pid_, &status, killed_by_us ? 0 : WNOHANG);
    if (done == pid_) break;
    if (done < 0 && errno != EINTR) {
      pid_ = -1;
      return absl::AbortedError(absl::StrCat(label, ": worker lost: ", std::strerror(errno)));
    }
    if (done == 0) {
      if (std::chrono::steady_clock::now() > give_up) {
        kill(pid_, SIGKILL);
        killed_by_us = true;
        lingered = true;
      } else {
        usleep(1000);
      }
    }
  }
  pid_ = -1;
  if (lingered) {
    return absl::AbortedError(
        absl::StrCat(label, ": worker closed its socket but did not exit; killed"));
  }
  if (WIFEXITED(status)) {
    return absl::AbortedError(
        absl::StrCat(label, ": worker exited with status ", WEXITSTATUS(status)));
  }
  const int signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  if (signal == SIGXCPU) {
    return absl::ResourceExhaustedError(
        absl::StrCat(label, ": worker exceeded its CPU time limit (SIGXCPU)"));
  }
  if (signal == SIGKILL && !killed_by_us) {
    return absl::ResourceExhaustedError(absl::StrCat(
        label, ": worker killed by signal 9 (SIGKILL): out of memory or CPU time limit"));
  }
  return absl::AbortedError(
      absl::StrCat(label, ": worker killed by signal ", signal, " (", SignalName(signal), ")"));
}

absl::Status WorkerProcess::ProtocolViolation(const std::string& label, std::string_view what) {
  Reap(label, true).IgnoreError();
  return absl::AbortedError(
      absl::StrCat(label, ": worker protocol violation: ", std::string(what), "; worker killed"));
}

absl::Status WorkerProcess::GrantCpuBudget(const std::string& label) {
  absl::StatusOr<rlim_t> used = CpuSecondsUsed(pid_);
  rlimit current{};
  if (!used.ok() || prlimit(pid_, RLIMIT_CPU, nullptr, &current) != 0) {
    return absl::InternalError(absl::StrCat(label, ": cannot read the worker's CPU time"));
  }
  const rlim_t budget = static_cast<rlim_t>(std::ceil(cpu_seconds_));
  const rlimit granted{std::min(*used + budget, current.rlim_max), current.rlim_max};
  if (prlimit(pid_, RLIMIT_CPU, &granted, nullptr) != 0) {
    return absl::InternalError(
        absl::StrCat(label, ": cannot set the worker's CPU limit: ", std::strerror(errno)));
  }
  return absl::OkStatus();
}

absl::StatusOr<metrics::Prediction> WorkerProcess::Predict(const scene::SceneInput& input,
                                                           const predictor::PredictRequest& request,
                                                           absl::Duration deadline) {
  const std::string label = absl::StrCat("scene '", input.scene_id, "'");
  if (!alive()) return absl::AbortedError(absl::StrCat(label, ": worker is not running"));
  TRAJBENCH_RETURN_IF_ERROR(CheckRequest(input, request));
  TRAJBENCH_RETURN_IF_ERROR(FlattenScene(input, &flat_));

  const size_t num_agents = request.output_agents.size();
  const uint64_t agents_offset = AlignUp(flat_.size());
  const uint64_t output_offset = AlignUp(agents_offset + num_agents * sizeof(int32_t));
  const size_t output_doubles = OutputStorageDoubles(request);
  const uint64_t needed = output_offset + output_doubles * sizeof(double);
  if (memory_.size() < needed) {
    const uint64_t page = 4096;
    const uint64_t bytes =
        std::max<uint64_t>(1 << 20, (needed + needed / 2 + page - 1) / page * page);
    TRAJBENCH_ASSIGN_OR_RETURN(memory_, SharedMemory::Create(bytes));
    memory_sent_ = false;
  }
  uint8_t* base = memory_.data();
  std::memcpy(base, flat_.data(), flat_.size());
  int32_t* agents = reinterpret_cast<int32_t*>(base + agents_offset);
  for (size_t i = 0; i < num_agents; ++i) agents[i] = request.output_agents[i];
  double* storage = reinterpret_cast<double*>(base + output_offset);
  std::fill(storage, storage + output_doubles, 0.0);

  TRAJBENCH_ASSIGN_OR_RETURN(const Pending pending, PendingMessage(socket_));
  if (pending == Pending::kMessage) {
    return ProtocolViolation(label, "a message was waiting before the request");
  }
  if (pending == Pending::kClosed) return Reap(label, false);
  if (absl::Status granted = GrantCpuBudget(label); !granted.ok()) {
    Reap(label, true).IgnoreError();
    return granted;
  }

  PredictMessage message;
  message.task = TaskBit(request.task);
  message.shm_bytes = memory_.size();
  message.scene_bytes = flat_.size();
  message.agents_offset = agents_offset;
  message.output_offset = output_offset;
  message.horizon_steps = request.horizon_steps;
  message.num_modes = request.num_modes;
  message.num_output_agents = static_cast<int32_t>(num_agents);
  message.dt = request.dt;
  message.seed = request.seed;
  message.sequence = ++sequence_;
  const MonotonicTime give_up = MonotonicDeadline(deadline);
  const absl::Status deadline_passed = absl::DeadlineExceededError(
      absl::StrCat(label, ": no answer within ", absl::ToInt64Milliseconds(deadline), " ms"));
  absl::Status sent = SendMessage(socket_, PackMessage(&message, sizeof(message), {}),
                                  memory_sent_ ? -1 : memory_.fd(), give_up);
  if (absl::IsDeadlineExceeded(sent)) {
    Reap(label, true).IgnoreError();
    return deadline_passed;
  }
  if (!sent.ok()) return Reap(label, false);
  memory_sent_ = true;
  std::string reply_bytes;
  const absl::Status received = ReceiveMessage(socket_, &reply_bytes, nullptr, give_up);
  if (absl::IsDeadlineExceeded(received)) {
    Reap(label, true).IgnoreError();
    return deadline_passed;
  }
  if (absl::IsUnavailable(received) || (received.ok() && reply_bytes.empty())) {
    return Reap(label, false);
  }
  if (!received.ok()) return ProtocolViolation(label, std::string(received.message()));
  PredictReply reply;
  std::vector<std::string_view> tails;
  absl::Status unpacked = absl::InternalError(
      absl::StrCat("reply of ", reply_bytes.size(), " bytes, ", sizeof(reply), " expected"));
  if (reply_bytes.size() >= sizeof(reply)) {
    std::memcpy(&reply, reply_bytes.data(), sizeof(reply));
    unpacked = UnpackMessage(reply_bytes, &reply, sizeof(reply), {reply.message_bytes}, &tails);
  }
  if (unpacked.ok() && reply.type != MessageType::kPredictReply) {
    unpacked = absl::InternalError("wrong message type");
  }
  if (unpacked.ok() && reply.sequence != message.sequence) {
    unpacked = absl::InternalError(
        absl::StrCat("reply numbered ", reply.sequence, ", ", message.sequence, " expected"));
  }
  if (!unpacked.ok()) {
    return ProtocolViolation(label, absl::StrCat("malformed reply: ", unpacked.message()));
  }
  const std::string text(tails[0]);
  if (reply.host_error != 0) {
    Reap(label, true).IgnoreError();
    return absl::Status(HostErrorCode(reply.host_error), absl::StrCat(label, ": worker: ", text));
  }
  trajbench_prediction_buffer output = MakeOutputBuffer(request, storage);
  output.num_modes = reply.num_modes;
  output.num_agents = reply.num_agents;
  output.num_steps = reply.num_steps;
  return ReadPluginOutput(input, request, reply.plugin_code, text.c_str(), output);
}

}  // namespace trajbench::plugin_host
