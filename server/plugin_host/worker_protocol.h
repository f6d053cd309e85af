// The messages between the host and trajbench-plugin-worker, over an AF_UNIX SOCK_SEQPACKET
// socketpair (one message per send, boundaries kept). Each message is a fixed header struct,
// followed by the variable-length strings its header counts. Both sides check every size they
// receive; the host never trusts a worker's reply beyond the shared memory it created.
//
// Sequence: host -> InitMessage (+ library path, config JSON); worker -> InitReply (status code 0
// and the plugin's info + name, version; or an absl code and the reason). Then per scene: host ->
// PredictMessage (+ a memfd by SCM_RIGHTS when the shared memory is new); worker -> PredictReply
// (+ the plugin's error message), echoing the message's sequence number. The host numbers its
// PredictMessages 1, 2, ... per worker; a reply with another number, or any message waiting before
// the host sends a request, is a protocol violation. Shared memory layout: flat scene at 0, output
// agents (int32) at agents_offset, output storage (plugin_call.h) at output_offset, each 8-byte
// aligned.
//
// Deadlines are points on the monotonic clock (std::chrono::steady_clock): a wall-clock step never
// shortens or stretches them. The host's end of the socket is non-blocking, so that neither a send
// nor a receive can outlast its deadline; the worker's end is blocking and uses kNoDeadline.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROTOCOL_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROTOCOL_H_

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace trajbench::plugin_host {

inline constexpr size_t kMaxMessageBytes = 64 * 1024;

using MonotonicTime = std::chrono::steady_clock::time_point;
inline constexpr MonotonicTime kNoDeadline = MonotonicTime::max();

// Now on the monotonic clock plus `timeout`.
MonotonicTime MonotonicDeadline(absl::Duration timeout);

enum class MessageType : uint32_t { kInit = 1, kInitReply = 2, kPredict = 3, kPredictReply = 4 };

struct InitMessage {
  MessageType type = MessageType::kInit;
  uint32_t path_bytes = 0;
  uint32_t config_bytes = 0;
  uint32_t reserved = 0;
  int64_t address_space_bytes = 0;
  double cpu_seconds = 0;
};

struct InitReply {
  MessageType type = MessageType::kInitReply;
  int32_t status_code = 0;  // absl::StatusCode; 0: the info fields are set
  int64_t parameter_count = 0;
  uint32_t supported_tasks = 0;  // TRAJBENCH_TASK_* bits
  int32_t num_modes = 0;
  int32_t thread_safe = 0;
  uint32_t name_bytes = 0;  // followed by name, version, message
  uint32_t version_bytes = 0;
  uint32_t message_bytes = 0;
};

struct PredictMessage {
  MessageType type = MessageType::kPredict;
  uint32_t task = 0;       // TRAJBENCH_TASK_* bit
  uint64_t shm_bytes = 0;  // size of the region (of the memfd sent with this message, if any)
  uint64_t scene_bytes = 0;
  uint64_t agents_offset = 0;
  uint64_t output_offset = 0;
  int32_t horizon_steps = 0;
  int32_t num_modes = 0;
  int32_t num_output_agents = 0;
  int32_t reserved = 0;
  double dt = 0;
  uint64_t seed = 0;
  uint64_t sequence = 0;
};

struct PredictReply {
  MessageType type = MessageType::kPredictReply;
  int32_t plugin_code = 0;  // trajbench_status of predict
  int32_t host_error = 0;   // absl::StatusCode of a worker-side failure before predict, else 0
  int32_t num_modes = 0;
  int32_t num_agents = 0;
  int32_t num_steps = 0;
  uint32_t message_bytes = 0;
  uint32_t reserved = 0;
  uint64_t sequence = 0;  // the PredictMessage's
};

// `header` bytes followed by `tails`, each truncated to fit kMaxMessageBytes.
std::string PackMessage(const void* header, size_t header_bytes,
                        std::initializer_list<std::string_view> tails);

// Copies the header out of `message` and splits the rest into tails of the given byte counts
// (which must add up to the rest exactly).
absl::Status UnpackMessage(std::string_view message, void* header, size_t header_bytes,
                           std::initializer_list<uint32_t> tail_bytes,
                           std::vector<std::string_view>* tails);

// Sends one message, with `fd` attached by SCM_RIGHTS when >= 0. MSG_NOSIGNAL: a dead peer is an
// error (Unavailable), never SIGPIPE. Retries on EINTR; on a full non-blocking socket waits for
// room until `deadline` (DeadlineExceeded).
absl::Status SendMessage(int socket, std::string_view message, int fd = -1,
                         MonotonicTime deadline = kNoDeadline);

// Receives one message into *message (EOF: an empty message and OK). When fd is non-null, a
// received fd is stored in *fd (close-on-exec); when it is null no control buffer is offered, and
// a message carrying fds is an error (the kernel closes them). A message longer than
// kMaxMessageBytes is an error (Internal). Retries on EINTR; on an empty non-blocking socket waits
// until `deadline` (DeadlineExceeded).
absl::Status ReceiveMessage(int socket, std::string* message, int* fd = nullptr,
                            MonotonicTime deadline = kNoDeadline);

enum class Pending { kNothing, kMessage, kClosed };

// Without waiting: whether a message (kMessage) or the peer's end of the stream or an empty
// message (kClosed) is waiting on `socket`.
absl::StatusOr<Pending> PendingMessage(int socket);

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_WORKER_PROTOCOL_H_
