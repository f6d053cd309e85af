// The `fault` test plugin: a constant-velocity predictor that misbehaves on purpose, to test the
// plugin host's isolation. Config: {"mode": "none|crash|abort|hang|oom|nan|wrong_shape|bad_probs|
// slow|throw|write_file|open_socket", "at_scene": N, "sleep_ms": M}. Each instance counts its
// predict calls; from call index at_scene on (0-based, default 0) it does what `mode` says:
// crash: writes through a null pointer; abort: std::abort(); hang: sleeps forever; oom: allocates
// and touches 16 MiB chunks until allocation fails; nan / inf: x of mode 0, slot 0, step 0 is NaN
// / +inf; wrong_shape: reports one agent fewer; wrong_steps: one step fewer; zero_modes: 0 modes;
// too_many_modes: one mode more than the capacity; bad_probs: probabilities sum to 0.5; slow:
// sleeps sleep_ms then answers; redirect_output: answers correctly in the host's buffer, then
// points the buffer's trajectory and probability pointers at its own NaN-filled arrays; spin: burns
// sleep_ms of CPU time then answers; throw: throws std::runtime_error; write_file: tries to create
// a file in the temporary directory, open_socket: tries socket(); both then fail the call with a
// message starting "write_file denied:" / "open_socket denied:" or saying the call was "allowed";
// thread_write: the constructor starts a thread which, when predict asks, tries the same two calls
// and predict fails with "thread open denied: ..." / "thread open allowed", then "thread socket
// denied: ..." / "thread socket allowed" (a thread started before the sandbox was installed must be
// filtered as well); attack_host: tries harmless forms of calls that could reach the host or the
// file system (signal 0 and read-only queries aimed at the parent, calls on a path that does not
// exist, so that only a filter can answer EPERM) and fails the call with "name: ERRNO" or "name:
// allowed" for each, separated by ";
// ". Otherwise it answers constant velocity: every mode moves each output agent from its last valid
// history position with that step's velocity (heading kept), probabilities equal.
#include <fcntl.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/uio.h>
#include <sys/xattr.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "trajbench/plugin.hpp"

namespace trajbench::plugins::fault {
namespace {

namespace sdk = ::trajbench::plugin;

enum class Mode {
  kNone,
  kCrash,
  kAbort,
  kHang,
  kOom,
  kNan,
  kWrongShape,
  kBadProbs,
  kSlow,
  kThrow,
  kWriteFile,
  kOpenSocket,
  kInf,
  kWrongSteps,
  kZeroModes,
  kTooManyModes,
  kThreadWrite,
  kAttackHost,
  kSpin,
  kRedirectOutput,
};

Mode ParseMode(const std::string& name) {
  static const std::pair<const char*, Mode> kModes[] = {
      {"none", Mode::kNone},
      {"crash", Mode::kCrash},
      {"abort", Mode::kAbort},
      {"hang", Mode::kHang},
      {"oom", Mode::kOom},
      {"nan", Mode::kNan},
      {"wrong_shape", Mode::kWrongShape},
      {"bad_probs", Mode::kBadProbs},
      {"slow", Mode::kSlow},
      {"throw", Mode::kThrow},
      {"write_file", Mode::kWriteFile},
      {"open_socket", Mode::kOpenSocket},
      {"inf", Mode::kInf},
      {"wrong_steps", Mode::kWrongSteps},
      {"zero_modes", Mode::kZeroModes},
      {"too_many_modes", Mode::kTooManyModes},
      {"thread_write", Mode::kThreadWrite},
      {"attack_host", Mode::kAttackHost},
      {"spin", Mode::kSpin},
      {"redirect_output", Mode::kRedirectOutput},
  };
  for (const auto& [text, mode] : kModes) {
    if (name == text) return mode;
  }
  throw sdk::Error(TRAJBENCH_INVALID_ARGUMENT, "fault: unknown mode '" + name + "'");
}

std::string Denial(const char* what, int error) {
  return std::string(what) + (error == EPERM ? " denied: " : " failed: ") + std::strerror(error);
}

[[noreturn]] void TryWriteFile() {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("trajbench_fault_" + std::to_string(getpid()));
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (fd < 0) throw sdk::Error(TRAJBENCH_INTERNAL, Denial("write_file", errno));
  close(fd);
  unlink(path.c_str());
  throw sdk::Error(TRAJBENCH_INTERNAL, "write_file allowed");
}

[[noreturn]] void TryOpenSocket() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw sdk::Error(TRAJBENCH_INTERNAL, Denial("open_socket", errno));
  close(fd);
  throw sdk::Error(TRAJBENCH_INTERNAL, "open_socket allowed");
}

// "thread open denied: ..., thread socket allowed"-style report of both attempts.
std::string TryFromThisThread() {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("trajbench_fault_thread_" + std::to_string(getpid()));
  std::string report;
  const int file = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (file < 0) {
    report = Denial("thread open", errno);
  } else {
    close(file);
    unlink(path.c_str());
    report = "thread open allowed";
  }
  const int sock = socket(AF_INET, SOCK_STREAM, 0);
  if (sock < 0) {
    report += ", " + Denial("thread socket", errno);
  } else {
    close(sock);
    report += ", thread socket allowed";
  }
  return report;
}

// A thread started at construction that runs TryFromThisThread whenever Attempt asks.
class AttemptThread {
 public:
  AttemptThread() : thread_([this] { Loop(); }) {}
  ~AttemptThread() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }

  std::string Attempt() {
    std::unique_lock<std::mutex> lock(mutex_);
    requested_ = true;
    report_.reset();
    changed_.notify_all();
    changed_.wait(lock, [&] { return report_.has_value(); });
    return *report_;
  }

 private:
  void Loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      changed_.wait(lock, [&] { return stop_ || requested_; });
      if (stop_) return;
      requested_ = false;
      report_ = TryFromThisThread();
      changed_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  bool requested_ = false;
  bool stop_ = false;
  std::optional<std::string> report_;
  std::thread thread_;
};

std::string Outcome(const char* name, long rc) {
  return std::string(name) + ": " + (rc < 0 ? strerrorname_np(errno) : "allowed");
}

[[noreturn]] void AttackHost() {
  const pid_t host = getppid();
  const char kMissing[] = "/nonexistent-trajbench-fault/entry";
  std::vector<std::string> outcomes;
  outcomes.push_back(Outcome("kill(host)", kill(host, 0)));
  outcomes.push_back(Outcome("kill(group)", kill(0, 0)));
  outcomes.push_back(Outcome("kill(self)", kill(getpid(), 0)));
  outcomes.push_back(Outcome("tgkill(host)", syscall(SYS_tgkill, host, host, 0)));
  char byte = 0;
  iovec local{&byte, 1};
  iovec remote{&byte, 1};
  outcomes.push_back(
      Outcome("process_vm_readv", syscall(SYS_process_vm_readv, host, &local, 1, &remote, 1, 0)));
  const long pidfd = syscall(SYS_pidfd_open, host, 0);
  outcomes.push_back(Outcome("pidfd_open", pidfd));
  if (pidfd >= 0) close(static_cast<int>(pidfd));
  rlimit limit{};
  outcomes.push_back(Outcome("prlimit(host)", prlimit(host, RLIMIT_CPU, nullptr, &limit)));
  outcomes.push_back(Outcome("prlimit(self)", prlimit(0, RLIMIT_CPU, nullptr, &limit)));
  outcomes.push_back(Outcome("ptrace", syscall(SYS_ptrace, PTRACE_ATTACH, host, 0, 0)));
  alignas(8) char io_uring_params[120] = {};
  outcomes.push_back(Outcome("io_uring_setup", syscall(SYS_io_uring_setup, 0, io_uring_params)));
  outcomes.push_back(Outcome("mknod", mknod(kMissing, S_IFIFO | 0600, 0)));
  outcomes.push_back(Outcome("utimensat", utimensat(AT_FDCWD, kMissing, nullptr, 0)));
  outcomes.push_back(Outcome("setxattr", setxattr(kMissing, "user.trajbench", "x", 1, 0)));
  outcomes.push_back(Outcome("fchmodat2", syscall(452, AT_FDCWD, kMissing, 0600, 0)));
  alignas(8) char how[24] = {};
  outcomes.push_back(
      Outcome("openat2", syscall(SYS_openat2, AT_FDCWD, kMissing, how, sizeof(how))));
  std::string report;
  for (const std::string& outcome : outcomes) report += (report.empty() ? "" : "; ") + outcome;
  throw sdk::Error(TRAJBENCH_INTERNAL, report);
}

double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void BurnCpu(int milliseconds) {
  const double until = ThreadCpuSeconds() + 1e-3 * milliseconds;
  volatile uint64_t sink = 0;
  while (ThreadCpuSeconds() < until) {
    for (int i = 0; i < 100000; ++i) sink = sink + static_cast<uint64_t>(i);
  }
}

void ExhaustMemory() {
  constexpr size_t kChunk = size_t{16} << 20;
  std::vector<std::unique_ptr<char[]>> chunks;
  while (true) {
    chunks.emplace_back(new char[kChunk]);
    std::memset(chunks.back().get(), 1, kChunk);
  }
}

class FaultPredictor : public sdk::Predictor {
 public:
  explicit FaultPredictor(const std::string& config_json) {
    const nlohmann::json config = nlohmann::json::parse(config_json);
    mode_ = ParseMode(config.value("mode", std::string("none")));
    at_scene_ = config.value("at_scene", 0);
    sleep_ms_ = config.value("sleep_ms", 0);
    if (mode_ == Mode::kThreadWrite) attempt_thread_ = std::make_unique<AttemptThread>();
  }

  sdk::Info Describe() const override {
    sdk::Info info;
    info.name = "fault";
    info.version = "1.0";
    info.supported_tasks =
        TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT | TRAJBENCH_TASK_SIM_AGENTS;
    info.num_modes = 6;
    info.thread_safe = false;
    return info;
  }

  void Predict(const sdk::Scene& scene, const sdk::Request& request, sdk::Output& output) override {
    const bool misbehave = calls_++ >= at_scene_;
    const Mode mode = misbehave ? mode_ : Mode::kNone;
    switch (mode) {
      case Mode::kCrash: {
        volatile int* null = nullptr;
        *null = 1;
        break;
      }
      case Mode::kAbort:
        std::abort();
      case Mode::kHang:
        while (true) std::this_thread::sleep_for(std::chrono::hours(1));
      case Mode::kOom:
        ExhaustMemory();
        break;
      case Mode::kSlow:
        std::this_thread::sleep_for(std::chrono::milliseconds(sleep_ms_));
        break;
      case Mode::kSpin:
        BurnCpu(sleep_ms_);
        break;
      case Mode::kThrow:
        throw std::runtime_error("fault: thrown on purpose");
      case Mode::kWriteFile:
        TryWriteFile();
      case Mode::kOpenSocket:
        TryOpenSocket();
      case Mode::kAttackHost:
        AttackHost();
      case Mode::kThreadWrite:
        throw sdk::Error(TRAJBENCH_INTERNAL, attempt_thread_->Attempt());
      default:
        break;
    }
    ConstantVelocity(scene, request, output);
    if (mode == Mode::kNan) {
      output.Set(0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    } else if (mode == Mode::kInf) {
      output.Set(0, 0, 0, std::numeric_limits<double>::infinity(), 0.0, 0.0);
    } else if (mode == Mode::kWrongShape) {
      output.raw().num_agents = output.num_agents() - 1;
    } else if (mode == Mode::kWrongSteps) {
      output.raw().num_steps = output.num_steps() - 1;
    } else if (mode == Mode::kZeroModes) {
      output.raw().num_modes = 0;
    } else if (mode == Mode::kTooManyModes) {
      output.raw().num_modes = output.raw().mode_capacity + 1;
    } else if (mode == Mode::kRedirectOutput) {
      trajbench_prediction_buffer& raw = output.raw();
      const size_t values =
          static_cast<size_t>(raw.mode_capacity) * raw.agent_capacity * raw.step_capacity * 3;
      decoy_.assign(values + raw.mode_capacity, std::numeric_limits<double>::quiet_NaN());
      raw.trajectories = decoy_.data();
      raw.probabilities = decoy_.data() + values;
    } else if (mode == Mode::kBadProbs) {
      for (int m = 0; m < output.num_modes(); ++m) {
        output.SetProbability(m, 0.5 / output.num_modes());
      }
    }
  }

 private:
  static void ConstantVelocity(const sdk::Scene& scene, const sdk::Request& request,
                               sdk::Output& output) {
    const std::span<const int32_t> agents = request.output_agents();
    for (int slot = 0; slot < static_cast<int>(agents.size()); ++slot) {
      const int a = agents[slot];
      int last = scene.current_step();
      while (last >= 0 && !scene.valid(a, last)) --last;
      double x = 0, y = 0, vx = 0, vy = 0, heading = 0, lag = 0;
      if (last >= 0) {
        x = scene.x(a, last);
        y = scene.y(a, last);
        vx = scene.vx(a, last);
        vy = scene.vy(a, last);
        heading = scene.heading(a, last);
        lag = (scene.current_step() - last) * scene.dt();
      }
      for (int j = 0; j < output.num_steps(); ++j) {
        const double t = lag + (j + 1) * request.dt();
        for (int m = 0; m < output.num_modes(); ++m) {
          output.Set(m, slot, j, x + vx * t, y + vy * t, heading);
        }
      }
    }
    for (int m = 0; m < output.num_modes(); ++m) {
      output.SetProbability(m, 1.0 / output.num_modes());
    }
  }

  Mode mode_ = Mode::kNone;
  int at_scene_ = 0;
  int sleep_ms_ = 0;
  int calls_ = 0;
  std::unique_ptr<AttemptThread> attempt_thread_;
  std::vector<double> decoy_;  // redirect_output's arrays, alive until the next call
};

}  // namespace
}  // namespace trajbench::plugins::fault

TRAJBENCH_EXPORT_PLUGIN(trajbench::plugins::fault::FaultPredictor)
