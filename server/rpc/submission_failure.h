// Recording that a submission failed, when nothing else can be done about it: FailOrReport asks
// the store to fail the submission with `reason`, and when the store refuses (it is gone, or the
// row is no longer running) writes one line to stderr naming the submission, the reason and the
// store's error, so that the operator sees what a restart will clean up.
#ifndef TRAJBENCH_SERVER_RPC_SUBMISSION_FAILURE_H_
#define TRAJBENCH_SERVER_RPC_SUBMISSION_FAILURE_H_

#include <cstdint>
#include <string>

#include "server/store/store.h"

namespace trajbench::rpc {

void FailOrReport(store::Store& store, int64_t id, const std::string& reason, int64_t now_unix_ms);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SUBMISSION_FAILURE_H_
