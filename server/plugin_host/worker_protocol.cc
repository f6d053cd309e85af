#include "server/plugin_host/worker_protocol.h"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace trajbench::plugin_host {
namespace {

absl::Status Errno(const char* what) {
  const std::string text = absl::StrCat("worker socket: ", what, ": ", std::strerror(errno));
  if (errno == EPIPE || errno == ECONNRESET) return absl::UnavailableError(text);
  return absl::InternalError(text);
}

// Waits for `events` on `socket` until `deadline`.
absl::Status WaitFor(int socket, short events, MonotonicTime deadline) {
  while (true) {
    int timeout_ms = -1;
    if (deadline != kNoDeadline) {
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) {
        return absl::DeadlineExceededError("deadline passed");
      }
      const int64_t ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
      timeout_ms = static_cast<int>(std::clamp<int64_t>(ms, 1, 1 << 30));
    }
    pollfd p{socket, events, 0};
    const int ready = poll(&p, 1, timeout_ms);
    if (ready > 0) return absl::OkStatus();
    if (ready < 0 && errno != EINTR) return Errno("poll");
  }
}

}  // namespace

MonotonicTime MonotonicDeadline(absl::Duration timeout) {
  const MonotonicTime now = std::chrono::steady_clock::now();
  if (timeout == absl::InfiniteDuration()) return kNoDeadline;
  const auto step = absl::ToChronoNanoseconds(timeout);
  return step >= kNoDeadline - now ? kNoDeadline : now + step;
}

std::string PackMessage(const void* header, size_t header_bytes,
                        std::initializer_list<std::string_view> tails) {
  std::string message(static_cast<const char*>(header), header_bytes);
  for (std::string_view tail : tails) message.append(tail);
  return message;
}

absl::Status UnpackMessage(std::string_view message, void* header, size_t header_bytes,
                           std::initializer_list<uint32_t> tail_bytes,
                           std::vector<std::string_view>* tails) {
  if (message.size() < header_bytes) {
    return absl::InternalError(
        absl::StrCat("worker message of ", message.size(), " bytes, ", header_bytes, " expected"));
  }
  std::memcpy(header, message.data(), header_bytes);
  size_t offset = header_bytes;
  tails->clear();
  for (uint32_t bytes : tail_bytes) {
    if (bytes > message.size() - offset) {
      return absl::InternalError("worker message shorter than its header says");
    }
    tails->push_back(message.substr(offset, bytes));
    offset += bytes;
  }
  if (offset != message.size()) {
    return absl::InternalError("worker message longer than its header says");
  }
  return absl::OkStatus();
}

absl::Status SendMessage(int socket, std::string_view message, int fd, MonotonicTime deadline) {
  if (message.size() > kMaxMessageBytes) {
    return absl::InvalidArgumentError(
        absl::StrCat("worker message of ", message.size(), " bytes is too long"));
  }
  iovec iov{const_cast<char*>(message.data()), message.size()};
  msghdr header{};
  header.msg_iov = &iov;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  if (fd >= 0) {
    header.msg_control = control;
    header.msg_controllen = sizeof(control);
    cmsghdr* cmsg = CMSG_FIRSTHDR(&header);
    cmsg->cmsg_level = SOL_SOCKET;
    cmsg->cmsg_type = SCM_RIGHTS;
    cmsg->cmsg_len = CMSG_LEN(sizeof(int));
    std::memcpy(CMSG_DATA(cmsg), &fd, sizeof(int));
  }
  while (true) {
    const ssize_t sent = sendmsg(socket, &header, MSG_NOSIGNAL);
    if (sent >= 0) return absl::OkStatus();
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (absl::Status room = WaitFor(socket, POLLOUT, deadline); !room.ok()) return room;
    } else if (errno != EINTR) {
      return Errno("send");
    }
  }
}

absl::Status ReceiveMessage(int socket, std::string* message, int* fd, MonotonicTime deadline) {
  message->resize(kMaxMessageBytes);
  iovec iov{message->data(), message->size()};
  msghdr header{};
  header.msg_iov = &iov;
  header.msg_iovlen = 1;
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(int))] = {};
  if (fd != nullptr) {
    header.msg_control = control;
    header.msg_controllen = sizeof(control);
    *fd = -1;
  }
  ssize_t received = 0;
  while (true) {
    // MSG_TRUNC: the real length of a longer message is returned, so it can be reported.
    received = recvmsg(socket, &header, MSG_CMSG_CLOEXEC | MSG_TRUNC);
    if (received >= 0) break;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      if (absl::Status ready = WaitFor(socket, POLLIN, deadline); !ready.ok()) {
        message->clear();
        return ready;
      }
    } else if (errno != EINTR) {
      message->clear();
      return Errno("receive");
    }
  }
  if (fd != nullptr) {
    for (cmsghdr* cmsg = CMSG_FIRSTHDR(&header); cmsg != nullptr;
         cmsg = CMSG_NXTHDR(&header, cmsg)) {
      if (cmsg->cmsg_level != SOL_SOCKET || cmsg->cmsg_type != SCM_RIGHTS) continue;
      const size_t count = (cmsg->cmsg_len - CMSG_LEN(0)) / sizeof(int);
      for (size_t i = 0; i < count; ++i) {
        int received_fd = -1;
        std::memcpy(&received_fd, CMSG_DATA(cmsg) + i * sizeof(int), sizeof(int));
        if (*fd < 0) {
          *fd = received_fd;
        } else {
          close(received_fd);
        }
      }
    }
  }
  const size_t length = static_cast<size_t>(received);
  if (length > kMaxMessageBytes || (header.msg_flags & MSG_TRUNC) != 0) {
    message->clear();
    return absl::InternalError(absl::StrCat("worker socket: message of ", length,
                                            " bytes, at most ", kMaxMessageBytes, " allowed"));
  }
  message->resize(length);
  if ((header.msg_flags & MSG_CTRUNC) != 0) {
    return absl::InternalError("worker socket: message with unexpected or too many fds");
  }
  return absl::OkStatus();
}

absl::StatusOr<Pending> PendingMessage(int socket) {
  while (true) {
    char byte = 0;
    const ssize_t peeked = recv(socket, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
    if (peeked > 0) return Pending::kMessage;
    if (peeked == 0) return Pending::kClosed;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Pending::kNothing;
    if (errno != EINTR) return Errno("peek");
  }
}

}  // namespace trajbench::plugin_host
