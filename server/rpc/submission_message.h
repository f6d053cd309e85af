// A stored submission with its results as the service reports it (trajbench.v1.Submission):
// SplitResult per evaluated split ("id", "ood", "id.r20p", ...; metrics without the subset
// prefix), MetricDelta per delta row, and with `per_scene` the ID split's scene rows
// (scene_offset, scene_limit; limit 0: every row). NotFound for an unknown id.
#ifndef TRAJBENCH_SERVER_RPC_SUBMISSION_MESSAGE_H_
#define TRAJBENCH_SERVER_RPC_SUBMISSION_MESSAGE_H_

#include <cstdint>

#include "absl/status/status.h"
#include "server/store/store.h"
#include "trajbench/v1/results.pb.h"

namespace trajbench::rpc {

struct SceneRowsWindow {
  bool per_scene = false;
  int limit = 0;
  int offset = 0;
};

absl::Status FillSubmission(store::Store& store, int64_t id, const SceneRowsWindow& scenes,
                            trajbench::v1::Submission& out);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_SUBMISSION_MESSAGE_H_
