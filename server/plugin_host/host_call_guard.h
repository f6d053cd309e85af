// The exception boundary of a host's Predict: the host's own work (flattening, buffers, message
// building) may throw std::bad_alloc or another standard exception; none may leave Predict.
// GuardHostCall runs `call` and turns such an exception into ResourceExhausted (out of memory) or
// Internal, naming the scene.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_HOST_CALL_GUARD_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_HOST_CALL_GUARD_H_

#include <exception>
#include <new>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "server/metrics/core/prediction.h"

namespace trajbench::plugin_host {

template <typename Call>
absl::StatusOr<metrics::Prediction> GuardHostCall(const std::string& scene_id, Call&& call) {
  try {
    return call();
  } catch (const std::bad_alloc&) {
    return absl::ResourceExhaustedError(
        absl::StrCat("scene '", scene_id, "': out of memory in the plugin host"));
  } catch (const std::exception& e) {
    return absl::InternalError(
        absl::StrCat("scene '", scene_id, "': plugin host error: ", e.what()));
  }
}

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_HOST_CALL_GUARD_H_
