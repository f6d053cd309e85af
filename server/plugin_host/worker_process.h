// One sandboxed worker process (trajbench-plugin-worker) serving one plugin instance.
//
// Start spawns the worker with posix_spawn (never a plain fork of the multithreaded host) from
// `spawner` (spawn_thread.h), in a session of its own (a signal to the host's process group never
// reaches it, and it cannot signal the host's group), with an empty signal mask and every signal
// at its default action, stdin on /dev/null, stdout onto stderr, stderr inherited, the worker's
// end of a SOCK_SEQPACKET socketpair as fd 3 (the host's end is non-blocking); sends the
// InitMessage and waits up to `startup_timeout` for the worker's InitReply. A library path plus
// config JSON too long for one message is an InvalidArgument before anything is spawned. A refusal
// (handshake, create, describe, sandbox) comes back as the worker's Status, its code limited to
// InvalidArgument, NotFound, FailedPrecondition, ResourceExhausted, Unimplemented or Internal
// (anything else becomes Internal); the info the worker reports is checked with the rules of
// PluginInstance::Create (plugin_library.h).
//
// Predict checks the request (plugin_call.h), writes the flat scene, the output agents and a
// zeroed output storage into shared memory (a new, larger memfd sent along when it does not fit),
// sets the worker's soft RLIMIT_CPU to the CPU seconds it has used (/proc/<pid>/stat, rounded up)
// plus cpu_seconds, so that cpu_seconds is a per-scene budget, then sends a numbered
// PredictMessage and waits for the reply until `deadline` after the send began (monotonic clock;
// the host's own preparation does not count). Outcomes besides the plugin's answer
// (plugin_call.h):
// - no answer in time (or no room to send): SIGKILL, reap, DeadlineExceeded "scene 'X': no answer
//   within N ms";
// - the worker died: reap, Aborted "scene 'X': worker killed by signal 11 (SIGSEGV)" or "worker
//   exited with status 134"; SIGXCPU, or a SIGKILL the host did not send (the kernel's OOM
//   killer) -> ResourceExhausted;
// - a protocol violation (a message waiting before the request, a reply that is short, oversized,
//   malformed or carries another sequence number): SIGKILL at once, Aborted "scene 'X': worker
//   protocol violation: ...";
// - a worker-side failure before predict (host_error): SIGKILL, the code limited to
//   ResourceExhausted or Internal, with the worker's message.
// After any of these alive() is false and the process is reaped, so that the next call runs on a
// fresh worker. The destructor closes the socket, kills and reaps a live worker: no zombies and
// no fds are left behind.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROCESS_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROCESS_H_

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "server/plugin_host/shared_memory.h"
#include "server/plugin_host/spawn_thread.h"
#include "server/predictor/predictor.h"

namespace trajbench::plugin_host {

struct WorkerConfig {
  std::string worker_path;
  std::string library_path;
  std::string config_json;
  int64_t address_space_bytes = 0;
  double cpu_seconds = 0;
};

class WorkerProcess {
 public:
  static absl::StatusOr<std::unique_ptr<WorkerProcess>> Start(const WorkerConfig& config,
                                                              SpawnThread& spawner,
                                                              absl::Duration startup_timeout);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  const predictor::PredictorInfo& info() const { return info_; }
  bool alive() const { return pid_ > 0; }

  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request,
                                              absl::Duration deadline);

 private:
  WorkerProcess(pid_t pid, int socket) : pid_(pid), socket_(socket) {}

  // Reaps the worker (killing it first when `kill_first`, or when it does not exit within a
  // moment) and describes its end for `label` ("scene 'X'" or "plugin 'path'").
  absl::Status Reap(const std::string& label, bool kill_first);

  // Kills and reaps the worker; Aborted naming the violation.
  absl::Status ProtocolViolation(const std::string& label, std::string_view what);

  // Sets the soft RLIMIT_CPU to the CPU time used so far plus cpu_seconds_.
  absl::Status GrantCpuBudget(const std::string& label);

  pid_t pid_;
  int socket_;
  double cpu_seconds_ = 0;
  uint64_t sequence_ = 0;
  predictor::PredictorInfo info_;
  SharedMemory memory_;
  bool memory_sent_ = false;
  std::vector<uint8_t> flat_;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROCESS_H_
