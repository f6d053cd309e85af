#include "clients/cli/remote_eval_client.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "clients/cli/server_channel.h"
#include "server/wire/scene_codec.h"

namespace trajbench::cli {
namespace {

using Stream = grpc::ClientReaderWriter<trajbench::v1::RemoteClientMessage,
                                        trajbench::v1::RemoteServerMessage>;

// Tasks handed from the reading thread to the workers; Close drops the tasks not yet taken (the
// call is over: nobody reads their answers) and wakes every waiting worker.
class TaskQueue {
 public:
  void Push(trajbench::v1::SceneTask task) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      tasks_.push_back(std::move(task));
    }
    changed_.notify_one();
  }
  void Close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
      tasks_.clear();
    }
    changed_.notify_all();
  }
  // False once closed and empty.
  bool Pop(trajbench::v1::SceneTask& task) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return closed_ || !tasks_.empty(); });
    if (tasks_.empty()) return false;
    task = std::move(tasks_.front());
    tasks_.pop_front();
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<trajbench::v1::SceneTask> tasks_;
  bool closed_ = false;
};

// The answer to one task: the prediction, or the reason it could not be made.
trajbench::v1::ScenePrediction Answer(predictor::Predictor& predictor,
                                      const trajbench::v1::SceneTask& task) {
  trajbench::v1::ScenePrediction answer;
  answer.set_sequence(task.sequence());
  absl::StatusOr<scene::SceneInput> input = wire::DecodeSceneInput(task.scene());
  if (!input.ok()) {
    answer.set_error(absl::StrCat("decoding the scene: ", input.status().message()));
    return answer;
  }
  absl::StatusOr<predictor::PredictRequest> request = wire::DecodePredictRequest(task.request());
  if (!request.ok()) {
    answer.set_error(absl::StrCat("decoding the request: ", request.status().message()));
    return answer;
  }
  for (const int agent : request->output_agents) {
    if (agent >= static_cast<int>(input->agents.size())) {
      answer.set_error(absl::StrCat("request.output_agents: agent ", agent, " of a scene with ",
                                    input->agents.size(), " agents"));
      return answer;
    }
  }
  absl::StatusOr<metrics::Prediction> prediction = predictor.Predict(*input, *request);
  if (!prediction.ok()) {
    answer.set_error(std::string(prediction.status().ToString()));
    return answer;
  }
  wire::EncodePrediction(*prediction, *answer.mutable_prediction());
  return answer;
}

}  // namespace

RemoteEvalOutcome RunRemoteEvaluation(trajbench::v1::Benchmark::Stub& stub,
                                      predictor::Predictor& predictor,
                                      const RemoteEvalSettings& settings) {
  RemoteEvalOutcome outcome;
  grpc::ClientContext context;
  AddBearerToken(context, settings.token);
  std::unique_ptr<Stream> stream = stub.RemoteEvaluate(&context);
  trajbench::v1::RemoteClientMessage start;
  *start.mutable_start() = settings.start;
  stream->Write(start);

  std::mutex write_mutex;
  std::atomic<int64_t> client_errors{0};
  TaskQueue queue;
  std::vector<std::thread> workers;
  const int threads = std::max(1, settings.threads);
  for (int i = 0; i < threads; ++i) {
    workers.emplace_back([&] {
      trajbench::v1::SceneTask task;
      while (queue.Pop(task)) {
        trajbench::v1::RemoteClientMessage message;
        *message.mutable_prediction() = Answer(predictor, task);
        if (!message.prediction().error().empty()) ++client_errors;
        std::lock_guard<std::mutex> lock(write_mutex);
        stream->Write(message);
      }
    });
  }

  trajbench::v1::RemoteServerMessage message;
  while (stream->Read(&message)) {
    if (message.has_task()) {
      ++outcome.tasks;
      queue.Push(std::move(*message.mutable_task()));
    } else if (message.has_accepted()) {
      outcome.accepted = message.accepted();
      if (settings.on_progress) {
        trajbench::v1::SubmissionProgress progress;
        progress.set_submission_id(message.accepted().submission_id());
        progress.set_status(trajbench::v1::SUBMISSION_STATUS_RUNNING);
        progress.set_scenes_total(message.accepted().scenes_total());
        settings.on_progress(progress);
      }
    } else if (message.has_progress()) {
      if (settings.on_progress) settings.on_progress(message.progress());
    } else if (message.has_result()) {
      outcome.result = message.result();
      break;
    }
  }
  queue.Close();
  for (std::thread& worker : workers) worker.join();
  {
    std::lock_guard<std::mutex> lock(write_mutex);
    stream->WritesDone();
  }
  // Drain what the server still sends (nothing after `result`) so that Finish can complete.
  while (stream->Read(&message)) {
  }
  outcome.status = stream->Finish();
  outcome.client_errors = client_errors.load();
  return outcome;
}

}  // namespace trajbench::cli
