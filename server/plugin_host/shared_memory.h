// A shared-memory region backed by a memfd, mapped read-write, used to pass a flat scene and the
// output buffer between the host and a worker process. The host creates it (Create: sized, then
// sealed against shrinking and growing so that the worker cannot make the host's mapping fault);
// the worker maps the fd it received (Map). A region never changes size: the host makes a new one
// when a scene does not fit. Move-only; the destructor unmaps and closes the fd.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_SHARED_MEMORY_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_SHARED_MEMORY_H_

#include <cstddef>
#include <cstdint>

#include "absl/status/statusor.h"

namespace trajbench::plugin_host {

class SharedMemory {
 public:
  SharedMemory() = default;
  static absl::StatusOr<SharedMemory> Create(size_t bytes);
  // Takes ownership of `fd` (closed on failure too); checks that the file holds `bytes`.
  static absl::StatusOr<SharedMemory> Map(int fd, size_t bytes);

  SharedMemory(SharedMemory&& other) noexcept;
  SharedMemory& operator=(SharedMemory&& other) noexcept;
  SharedMemory(const SharedMemory&) = delete;
  SharedMemory& operator=(const SharedMemory&) = delete;
  ~SharedMemory();

  uint8_t* data() const { return data_; }
  size_t size() const { return size_; }
  int fd() const { return fd_; }

 private:
  SharedMemory(int fd, uint8_t* data, size_t size) : fd_(fd), data_(data), size_(size) {}
  void Reset();

  int fd_ = -1;
  uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_SHARED_MEMORY_H_
