#include "server/rpc/server_state.h"

#include <chrono>

namespace trajbench::rpc {

int64_t NowUnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace trajbench::rpc
