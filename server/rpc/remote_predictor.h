// RemotePredictor: the Predictor of a RemoteEvaluate call. Predict sends the scene as a
// `task` through `send` and waits for the client's answer, which the call's reader thread hands
// over with Deliver; Close ends the session (stream dropped, call cancelled, server stopping).
//
// Flow control: at most `max_in_flight` tasks are unanswered at any time. A task whose answer
// does not arrive within `deadline` fails its scene (DeadlineExceeded) but keeps its slot until
// its late answer arrives, so a client that never answers never receives more than
// `max_in_flight` tasks; a Predict that finds no free slot within `deadline` fails likewise.
//
// Predict's errors (the predictor contract, server/predictor/predictor.h), each naming the scene:
// - InvalidArgument: the answer fails decoding (wire/scene_codec.h) or validation against the
//   request (metrics::ValidatePrediction; agents in the request's order);
// - Internal: the client answered with an `error` (its text);
// - DeadlineExceeded: no answer / no slot within the deadline;
// - Unavailable: the session is closed (the reason given to Close), or `send` failed.
// Deliver ignores answers with an unknown or already answered sequence number (their scene fails
// by its deadline) and counts them. Thread-safe.
#ifndef TRAJBENCH_SERVER_RPC_REMOTE_PREDICTOR_H_
#define TRAJBENCH_SERVER_RPC_REMOTE_PREDICTOR_H_

#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "absl/time/time.h"
#include "server/predictor/predictor.h"
#include "trajbench/v1/service.pb.h"

namespace trajbench::rpc {

class RemotePredictor : public predictor::Predictor {
 public:
  // Writes one server message to the stream (serialised by the caller); false: the stream broke.
  using Send = std::function<bool(const trajbench::v1::RemoteServerMessage&)>;
  // The task's split label ("id", "ood", "id.r20p", ...) for a scene.
  using SplitOf = std::function<std::string(const scene::SceneInput&)>;

  RemotePredictor(predictor::PredictorInfo info, int max_in_flight, absl::Duration deadline,
                  Send send, SplitOf split_of);

  const predictor::PredictorInfo& info() const override { return info_; }
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override;

  void Deliver(const trajbench::v1::ScenePrediction& answer);
  // Idempotent: the first reason is kept. Every waiting and later Predict returns Unavailable.
  void Close(const std::string& reason);

  std::optional<std::string> closed_reason() const;
  int64_t tasks_sent() const;
  int64_t unmatched_answers() const;

 private:
  struct Pending {
    bool answered = false;
    bool abandoned = false;  // its Predict gave up (deadline); the slot is freed by the answer
    trajbench::v1::ScenePrediction answer;
  };

  absl::StatusOr<metrics::Prediction> CheckAnswer(const scene::SceneInput& input,
                                                  const predictor::PredictRequest& request,
                                                  const trajbench::v1::ScenePrediction& answer);

  predictor::PredictorInfo info_;
  const int max_in_flight_;
  const absl::Duration deadline_;
  Send send_;
  SplitOf split_of_;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<uint64_t, std::shared_ptr<Pending>> pending_;  // unanswered tasks by sequence
  uint64_t next_sequence_ = 1;
  int64_t tasks_sent_ = 0;
  int64_t unmatched_answers_ = 0;
  std::optional<std::string> closed_reason_;
};

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_REMOTE_PREDICTOR_H_
