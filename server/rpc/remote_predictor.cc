#include "server/rpc/remote_predictor.h"

#include <chrono>
#include <utility>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "google/protobuf/arena.h"
#include "server/metrics/core/prediction.h"
#include "server/wire/scene_codec.h"

namespace trajbench::rpc {
namespace {

constexpr size_t kTaskArenaBlockBytes = 256 * 1024;

std::chrono::steady_clock::time_point DeadlineFromNow(absl::Duration deadline) {
  return std::chrono::steady_clock::now() + absl::ToChronoNanoseconds(deadline);
}

std::string AgentList(const std::vector<int>& agents) {
  std::string text = "[";
  for (size_t i = 0; i < agents.size(); ++i) {
    absl::StrAppend(&text, i == 0 ? "" : ", ", agents[i]);
  }
  return text + "]";
}

}  // namespace

RemotePredictor::RemotePredictor(predictor::PredictorInfo info, int max_in_flight,
                                 absl::Duration deadline, Send send, SplitOf split_of)
    : info_(std::move(info)),
      max_in_flight_(max_in_flight),
      deadline_(deadline),
      send_(std::move(send)),
      split_of_(std::move(split_of)) {}

absl::StatusOr<metrics::Prediction> RemotePredictor::Predict(
    const scene::SceneInput& input, const predictor::PredictRequest& request) {
  const auto closed_error = [&](const std::string& reason) {
    return absl::UnavailableError(absl::StrCat("scene ", input.scene_id, ": ", reason));
  };
  uint64_t sequence = 0;
  auto pending = std::make_shared<Pending>();
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto slot_deadline = DeadlineFromNow(deadline_);
    const bool free = changed_.wait_until(lock, slot_deadline, [&] {
      return closed_reason_.has_value() || static_cast<int>(pending_.size()) < max_in_flight_;
    });
    if (closed_reason_.has_value()) return closed_error(*closed_reason_);
    if (!free) {
      return absl::DeadlineExceededError(absl::StrCat(
          "scene ", input.scene_id, ": no free in-flight slot within ",
          absl::FormatDuration(deadline_), " (", max_in_flight_, " tasks unanswered)"));
    }
    sequence = next_sequence_++;
    pending_[sequence] = pending;
    ++tasks_sent_;
  }

  // The task's many small sub-messages come from one arena, freed at once after sending.
  google::protobuf::ArenaOptions arena_options;
  arena_options.start_block_size = kTaskArenaBlockBytes;
  arena_options.max_block_size = kTaskArenaBlockBytes;
  google::protobuf::Arena arena(arena_options);
  auto* message =
      google::protobuf::Arena::CreateMessage<trajbench::v1::RemoteServerMessage>(&arena);
  trajbench::v1::SceneTask& task = *message->mutable_task();
  task.set_sequence(sequence);
  task.set_split(split_of_(input));
  wire::EncodeSceneInput(input, *task.mutable_scene());
  wire::EncodePredictRequest(request, *task.mutable_request());
  const auto answer_deadline = DeadlineFromNow(deadline_);
  if (!send_(*message)) {
    Close("the stream to the client broke while sending a task");
  }

  std::unique_lock<std::mutex> lock(mutex_);
  const bool answered = changed_.wait_until(
      lock, answer_deadline, [&] { return pending->answered || closed_reason_.has_value(); });
  if (!answered) {
    pending->abandoned = true;
    return absl::DeadlineExceededError(absl::StrCat("scene ", input.scene_id, ": no answer within ",
                                                    absl::FormatDuration(deadline_)));
  }
  if (!pending->answered) return closed_error(*closed_reason_);
  const trajbench::v1::ScenePrediction answer = std::move(pending->answer);
  lock.unlock();
  return CheckAnswer(input, request, answer);
}

absl::StatusOr<metrics::Prediction> RemotePredictor::CheckAnswer(
    const scene::SceneInput& input, const predictor::PredictRequest& request,
    const trajbench::v1::ScenePrediction& answer) {
  if (!answer.error().empty()) {
    return absl::InternalError(
        absl::StrCat("scene ", input.scene_id, ": the client failed: ", answer.error()));
  }
  const bool sim_agents = request.task == homogenize::Task::kSimAgents;
  trajbench::v1::Prediction message = answer.prediction();
  if (message.num_modes() < 1 || message.num_modes() > request.num_modes) {
    return absl::InvalidArgumentError(absl::StrCat("scene ", input.scene_id,
                                                   ": prediction.num_modes: ", message.num_modes(),
                                                   ", 1 to ", request.num_modes, " expected"));
  }
  if (sim_agents && message.probabilities().empty()) {
    // Rollouts are equally likely; the client need not say so.
    for (int m = 0; m < message.num_modes(); ++m) message.add_probabilities(1.0);
  }
  absl::StatusOr<metrics::Prediction> prediction = wire::DecodePrediction(message);
  if (!prediction.ok()) {
    return absl::InvalidArgumentError(
        absl::StrCat("scene ", input.scene_id, ": ", prediction.status().message()));
  }
  if (prediction->agents != request.output_agents) {
    return absl::InvalidArgumentError(absl::StrCat(
        "scene ", input.scene_id, ": prediction.agents: ", AgentList(prediction->agents),
        ", the request's output_agents ", AgentList(request.output_agents), " expected"));
  }
  if (sim_agents) {
    prediction->probabilities.assign(static_cast<size_t>(prediction->num_modes),
                                     1.0 / prediction->num_modes);
  }
  metrics::PredictionRequirements requirements;
  requirements.num_steps = request.horizon_steps;
  requirements.min_modes = sim_agents ? request.num_modes : 1;
  requirements.max_modes = request.num_modes;
  requirements.agents = request.output_agents;
  requirements.probabilities_sum_to_one = true;
  if (absl::Status valid = metrics::ValidatePrediction(input, *prediction, requirements);
      !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("client prediction: ", valid.message()));
  }
  return prediction;
}

void RemotePredictor::Deliver(const trajbench::v1::ScenePrediction& answer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = pending_.find(answer.sequence());
    if (it == pending_.end()) {
      ++unmatched_answers_;
      return;
    }
    std::shared_ptr<Pending> pending = it->second;
    pending_.erase(it);
    if (!pending->abandoned) {
      pending->answered = true;
      pending->answer = answer;
    }
  }
  changed_.notify_all();
}

void RemotePredictor::Close(const std::string& reason) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!closed_reason_.has_value()) closed_reason_ = reason;
  }
  changed_.notify_all();
}

std::optional<std::string> RemotePredictor::closed_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_reason_;
}

int64_t RemotePredictor::tasks_sent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return tasks_sent_;
}

int64_t RemotePredictor::unmatched_answers() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return unmatched_answers_;
}

}  // namespace trajbench::rpc
