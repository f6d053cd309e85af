#include "server/rpc/submission_failure.h"

#include <iostream>

#include "absl/status/status.h"

namespace trajbench::rpc {

void FailOrReport(store::Store& store, int64_t id, const std::string& reason, int64_t now_unix_ms) {
  const absl::Status failed = store.FailSubmission(id, reason, now_unix_ms);
  if (!failed.ok()) {
    std::cerr << "trajbench serve: submission " << id << ": recording the failure \"" << reason
              << "\" failed: " << failed << std::endl;
  }
}

}  // namespace trajbench::rpc
