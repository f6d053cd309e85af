// RemoteEvaluate against a real BenchmarkServer on loopback: the metrics of a remote model, the
// failed-scene paths, the per-scene deadline, flow control, dropped streams and the protocol
// errors. The suite is hand-built (tests/unit/eval/eval_fixtures.h): straight-line scenes whose
// truth is known, so every expected metric is derived by hand below.
#include "server/rpc/remote_evaluate.h"

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "clients/cli/remote_eval_client.h"
#include "clients/cli/server_channel.h"
#include "server/rpc/server.h"
#include "server/store/store.h"
#include "server/wire/scene_codec.h"
#include "tests/unit/eval/eval_fixtures.h"
#include "trajbench/v1/service.grpc.pb.h"

namespace trajbench::rpc {
namespace {

using eval::testing::kFuture;
using eval::testing::kHistory;
using eval::testing::ShiftingPredictor;
using eval::testing::StraightScene;
using eval::testing::UniqueTempPath;
using eval::testing::WriteCache;
using ::testing::HasSubstr;

constexpr int kIdScenes = 4;
constexpr int kOodScenes = 3;
constexpr char kSuite[] = "test-marginal";

std::vector<scene::Scene> Scenes(const std::string& prefix, int count) {
  std::vector<scene::Scene> scenes;
  for (int i = 0; i < count; ++i) {
    scenes.push_back(StraightScene(absl::StrCat(prefix, i), 10.0 * i));
  }
  return scenes;
}

// Offset 0.1 (j + 1) m sideways at future step j (j = 0..5): displacement errors 0.1 .. 0.6 m,
// so ADE = (0.1 + ... + 0.6) / 6 = 2.1 / 6 = 0.35 m and FDE = 0.6 m in every scene and mode.
double GrowingOffset(const std::string&, int step) { return 0.1 * (step + 1); }
constexpr double kExpectedAde = 0.35;
constexpr double kExpectedFde = 0.6;

class RemoteEvaluateTest : public ::testing::Test {
 protected:
  void StartServer(int deadline_ms = 5000, int max_in_flight = 8) {
    dir_ = UniqueTempPath("dir");
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    id_scenes_ = Scenes("id-", kIdScenes);
    ood_scenes_ = Scenes("ood-", kOodScenes);
    const std::string id_cache =
        WriteCache(dir_ + "/id.cache", homogenize::Task::kMarginal, id_scenes_);
    const std::string ood_cache =
        WriteCache(dir_ + "/ood.cache", homogenize::Task::kMarginal, ood_scenes_);
    const std::string config_path = dir_ + "/suites.json";
    std::ofstream(config_path) << absl::StrCat(
        R"({"suites": [{"name": ")", kSuite, R"(", "task": "marginal", "horizon_steps": )", kFuture,
        R"(, "id": {"name": "a-val", "cache": ")", id_cache,
        R"("}, "ood": {"name": "b-val", "cache": ")", ood_cache,
        R"("}, "metric": "ood.minFDE6", "order": "asc", "metrics": ["minADE6", "minFDE6"]}]})");
    const std::string db_path = dir_ + "/server.db";
    std::filesystem::remove(db_path);
    {
      absl::StatusOr<std::unique_ptr<store::Store>> store = store::Store::Open(db_path);
      ASSERT_TRUE(store.ok()) << store.status();
      absl::StatusOr<std::string> token = (*store)->CreateToken("alice", "test", NowUnixMs());
      ASSERT_TRUE(token.ok()) << token.status();
      token_ = *token;
    }
    ServerOptions options;
    options.config_path = config_path;
    options.db_path = db_path;
    options.data_dir = dir_ + "/data";
    options.remote_deadline_ms = deadline_ms;
    options.remote_max_in_flight = max_in_flight;
    options.limits.max_per_day = 100;
    options.limits.max_concurrent = 10;
    absl::StatusOr<std::unique_ptr<BenchmarkServer>> server = BenchmarkServer::Start(options);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = std::move(*server);
    stub_ = trajbench::v1::Benchmark::NewStub(
        cli::OpenServerChannel(absl::StrCat("127.0.0.1:", server_->port())));
  }

  void TearDown() override {
    if (server_ != nullptr) server_->Shutdown();
  }

  trajbench::v1::RemoteStart Start(int max_in_flight = 4) const {
    trajbench::v1::RemoteStart start;
    start.set_suite(kSuite);
    start.set_name("remote-test");
    start.set_version("1");
    start.set_trained_on("a-train");
    start.set_max_in_flight(max_in_flight);
    return start;
  }

  cli::RemoteEvalOutcome Evaluate(predictor::Predictor& predictor, int max_in_flight = 4) {
    cli::RemoteEvalSettings settings;
    settings.token = token_;
    settings.start = Start(max_in_flight);
    settings.threads = 3;
    return cli::RunRemoteEvaluation(*stub_, predictor, settings);
  }

  // The stored submission as GetSubmission reports it.
  trajbench::v1::Submission Stored(int64_t id) {
    grpc::ClientContext context;
    trajbench::v1::GetSubmissionRequest request;
    request.set_id(id);
    trajbench::v1::Submission submission;
    const grpc::Status status = stub_->GetSubmission(&context, request, &submission);
    EXPECT_TRUE(status.ok()) << status.error_message();
    return submission;
  }

  // Waits until the stored submission is no longer running (or 10 s have passed).
  trajbench::v1::Submission WaitSettled(int64_t id) {
    trajbench::v1::Submission submission;
    for (int i = 0; i < 200; ++i) {
      submission = Stored(id);
      if (submission.status() != trajbench::v1::SUBMISSION_STATUS_RUNNING) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return submission;
  }

  std::vector<scene::Scene> AllScenes() const {
    std::vector<scene::Scene> all = id_scenes_;
    all.insert(all.end(), ood_scenes_.begin(), ood_scenes_.end());
    return all;
  }

  std::vector<scene::Scene> id_scenes_;
  std::vector<scene::Scene> ood_scenes_;
  std::string token_;
  std::string dir_;  // every file of the test (removed when the test ends: UniqueTempPath)
  std::unique_ptr<BenchmarkServer> server_;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub_;
};

const trajbench::v1::SplitResult* FindSplit(const trajbench::v1::Submission& submission,
                                            const std::string& split) {
  for (const trajbench::v1::SplitResult& result : submission.results()) {
    if (result.split() == split) return &result;
  }
  return nullptr;
}

std::optional<double> FindMetric(const trajbench::v1::SplitResult& split, const std::string& name) {
  for (const trajbench::v1::MetricValue& metric : split.metrics()) {
    if (metric.name() == name) return metric.value();
  }
  return std::nullopt;
}

TEST_F(RemoteEvaluateTest, RemoteModelGetsTheMetricsOfALocalEvaluation) {
  StartServer();
  ShiftingPredictor model(AllScenes(), GrowingOffset);
  const cli::RemoteEvalOutcome outcome = Evaluate(model);
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  ASSERT_TRUE(outcome.result.has_value());
  ASSERT_TRUE(outcome.accepted.has_value());
  EXPECT_EQ(outcome.accepted->scenes_total(), kIdScenes + kOodScenes);
  EXPECT_EQ(outcome.accepted->max_in_flight(), 4);
  EXPECT_EQ(outcome.tasks, kIdScenes + kOodScenes);
  EXPECT_EQ(outcome.result->status(), trajbench::v1::SUBMISSION_STATUS_FINISHED);
  EXPECT_EQ(outcome.result->kind(), trajbench::v1::SUBMISSION_KIND_REMOTE);
  EXPECT_EQ(outcome.result->name(), "remote-test");
  EXPECT_EQ(outcome.result->trained_on(), "a-train");
  for (const auto& [split, scenes] : {std::pair{"id", kIdScenes}, std::pair{"ood", kOodScenes}}) {
    const trajbench::v1::SplitResult* result = FindSplit(*outcome.result, split);
    ASSERT_NE(result, nullptr) << split;
    EXPECT_EQ(result->scenes(), scenes);
    EXPECT_EQ(result->failed_scenes(), 0);
    EXPECT_NEAR(FindMetric(*result, "minADE6").value_or(-1.0), kExpectedAde, 1e-9) << split;
    EXPECT_NEAR(FindMetric(*result, "minFDE6").value_or(-1.0), kExpectedFde, 1e-9) << split;
  }
  // The stored submission is the one the client received.
  EXPECT_EQ(Stored(outcome.result->id()).status(), trajbench::v1::SUBMISSION_STATUS_FINISHED);
}

// Wraps the shifting model and spoils chosen scenes' answers on the client side.
class SpoilingPredictor : public predictor::Predictor {
 public:
  explicit SpoilingPredictor(ShiftingPredictor& inner) : inner_(inner) {}
  const predictor::PredictorInfo& info() const override { return inner_.info(); }
  absl::StatusOr<metrics::Prediction> Predict(const scene::SceneInput& input,
                                              const predictor::PredictRequest& request) override {
    absl::StatusOr<metrics::Prediction> prediction = inner_.Predict(input, request);
    if (!prediction.ok()) return prediction;
    if (input.scene_id == "id-0") {
      prediction->values[4] = std::numeric_limits<double>::quiet_NaN();
    } else if (input.scene_id == "id-1") {
      prediction->num_steps -= 1;  // one step short of the horizon: a wrong shape
      prediction->values.resize(prediction->values.size() -
                                static_cast<size_t>(prediction->num_modes) * 3);
    } else if (input.scene_id == "id-2") {
      return absl::InternalError("the model crashed on purpose");
    }
    return prediction;
  }

 private:
  ShiftingPredictor& inner_;
};

TEST_F(RemoteEvaluateTest, BadAnswersAreFailedScenes) {
  StartServer();
  ShiftingPredictor shifting(AllScenes(), GrowingOffset);
  SpoilingPredictor model(shifting);
  const cli::RemoteEvalOutcome outcome = Evaluate(model);
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  ASSERT_TRUE(outcome.result.has_value());
  EXPECT_EQ(outcome.client_errors, 1);  // id-2
  const trajbench::v1::SplitResult* id = FindSplit(*outcome.result, "id");
  ASSERT_NE(id, nullptr);
  // id-0 (NaN), id-1 (shape), id-2 (client error) failed; id-3 scored.
  EXPECT_EQ(id->scenes(), kIdScenes);
  EXPECT_EQ(id->failed_scenes(), 3);
  const trajbench::v1::SplitResult* ood = FindSplit(*outcome.result, "ood");
  ASSERT_NE(ood, nullptr);
  EXPECT_EQ(ood->failed_scenes(), 0);
}

// A hand-driven client: reads the server's messages on a thread, answers as `answer` says.
class RawClient {
 public:
  RawClient(trajbench::v1::Benchmark::Stub& stub, const std::string& token) {
    if (!token.empty()) cli::AddBearerToken(context_, token);
    stream_ = stub.RemoteEvaluate(&context_);
  }
  bool Send(const trajbench::v1::RemoteClientMessage& message) { return stream_->Write(message); }
  bool Read(trajbench::v1::RemoteServerMessage& message) { return stream_->Read(&message); }
  void Cancel() { context_.TryCancel(); }
  grpc::Status Finish() {
    stream_->WritesDone();
    trajbench::v1::RemoteServerMessage message;
    while (stream_->Read(&message)) {
    }
    return stream_->Finish();
  }

 private:
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<trajbench::v1::RemoteClientMessage,
                                           trajbench::v1::RemoteServerMessage>>
      stream_;
};

trajbench::v1::RemoteClientMessage StartMessage(const trajbench::v1::RemoteStart& start) {
  trajbench::v1::RemoteClientMessage message;
  *message.mutable_start() = start;
  return message;
}

TEST_F(RemoteEvaluateTest, UnansweredAndUnknownSequenceScenesFailByTheDeadline) {
  StartServer(/*deadline_ms=*/300);
  ShiftingPredictor model(AllScenes(), GrowingOffset);
  RawClient client(*stub_, token_);
  ASSERT_TRUE(client.Send(StartMessage(Start())));
  trajbench::v1::RemoteServerMessage message;
  std::optional<trajbench::v1::Submission> result;
  while (client.Read(message)) {
    if (message.has_result()) {
      result = message.result();
      break;
    }
    if (!message.has_task()) continue;
    const trajbench::v1::SceneTask& task = message.task();
    if (task.scene().scene_id() == "id-1") continue;  // never answered
    absl::StatusOr<scene::SceneInput> input = wire::DecodeSceneInput(task.scene());
    absl::StatusOr<predictor::PredictRequest> request = wire::DecodePredictRequest(task.request());
    ASSERT_TRUE(input.ok() && request.ok());
    absl::StatusOr<metrics::Prediction> prediction = model.Predict(*input, *request);
    ASSERT_TRUE(prediction.ok());
    trajbench::v1::RemoteClientMessage answer;
    // id-3 is answered under a sequence number the server never sent.
    answer.mutable_prediction()->set_sequence(
        task.scene().scene_id() == "id-3" ? task.sequence() + 1000 : task.sequence());
    wire::EncodePrediction(*prediction, *answer.mutable_prediction()->mutable_prediction());
    ASSERT_TRUE(client.Send(answer));
  }
  const grpc::Status status = client.Finish();
  ASSERT_TRUE(status.ok()) << status.error_message();
  ASSERT_TRUE(result.has_value());
  const trajbench::v1::SplitResult* id = FindSplit(*result, "id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->failed_scenes(), 2);  // id-1 and id-3
  EXPECT_NEAR(FindMetric(*id, "minFDE6").value_or(-1.0), kExpectedFde, 1e-9);
}

TEST_F(RemoteEvaluateTest, ClientNeverAnsweringReceivesExactlyMaxInFlightTasks) {
  StartServer(/*deadline_ms=*/20000);
  RawClient client(*stub_, token_);
  ASSERT_TRUE(client.Send(StartMessage(Start(/*max_in_flight=*/3))));
  std::atomic<int> tasks{0};
  std::atomic<bool> accepted{false};
  std::thread reader([&] {
    trajbench::v1::RemoteServerMessage message;
    while (client.Read(message)) {
      if (message.has_task()) ++tasks;
      if (message.has_accepted()) accepted = true;
    }
  });
  for (int i = 0; i < 100 && tasks.load() < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Long enough for any further task to arrive if the window leaked.
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_TRUE(accepted.load());
  EXPECT_EQ(tasks.load(), 3);
  client.Cancel();
  reader.join();
  client.Finish();
}

TEST_F(RemoteEvaluateTest, DroppedStreamLeavesAFailedSubmissionWithoutResults) {
  StartServer();
  RawClient client(*stub_, token_);
  ASSERT_TRUE(client.Send(StartMessage(Start())));
  trajbench::v1::RemoteServerMessage message;
  int64_t submission_id = 0;
  while (client.Read(message)) {
    if (message.has_accepted()) submission_id = message.accepted().submission_id();
    if (message.has_task()) break;  // one task received, then the client goes away
  }
  ASSERT_GT(submission_id, 0);
  client.Cancel();
  client.Finish();
  const trajbench::v1::Submission stored = WaitSettled(submission_id);
  EXPECT_EQ(stored.status(), trajbench::v1::SUBMISSION_STATUS_FAILED);
  EXPECT_FALSE(stored.failure_reason().empty());
  EXPECT_EQ(stored.results_size(), 0);
  EXPECT_EQ(stored.deltas_size(), 0);
}

TEST_F(RemoteEvaluateTest, TasksCarryOnlyTheHistory) {
  StartServer();
  RawClient client(*stub_, token_);
  ASSERT_TRUE(client.Send(StartMessage(Start())));
  trajbench::v1::RemoteServerMessage message;
  bool checked = false;
  while (client.Read(message)) {
    if (!message.has_task()) continue;
    const trajbench::v1::SceneTask& task = message.task();
    EXPECT_EQ(task.split(), "id");  // the ID split comes first
    EXPECT_EQ(task.scene().num_history_steps(), kHistory);
    ASSERT_EQ(task.scene().agents_size(), 1);
    // kHistory (x, y) points, nothing of the kFuture future steps.
    EXPECT_EQ(task.scene().agents(0).positions_size(), 2 * kHistory);
    EXPECT_EQ(task.scene().agents(0).velocities_size(), 2 * kHistory);
    EXPECT_EQ(task.scene().agents(0).headings_size(), kHistory);
    EXPECT_EQ(task.request().horizon_steps(), kFuture);
    checked = true;
    break;
  }
  EXPECT_TRUE(checked);
  client.Cancel();
  client.Finish();
}

TEST_F(RemoteEvaluateTest, ProtocolErrorsAreInvalidArgument) {
  StartServer();
  {
    RawClient client(*stub_, token_);
    trajbench::v1::RemoteClientMessage prediction;
    prediction.mutable_prediction()->set_sequence(1);
    ASSERT_TRUE(client.Send(prediction));
    const grpc::Status status = client.Finish();
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(status.error_message(), HasSubstr("start"));
  }
  {
    RawClient client(*stub_, token_);
    EXPECT_EQ(client.Finish().error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  }
  {
    RawClient client(*stub_, token_);
    trajbench::v1::RemoteStart start = Start();
    start.set_max_in_flight(0);
    ASSERT_TRUE(client.Send(StartMessage(start)));
    const grpc::Status status = client.Finish();
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(status.error_message(), HasSubstr("start.max_in_flight"));
  }
  {
    RawClient client(*stub_, token_);
    trajbench::v1::RemoteStart start = Start();
    start.set_metadata_json("[1, 2]");
    ASSERT_TRUE(client.Send(StartMessage(start)));
    EXPECT_THAT(client.Finish().error_message(), HasSubstr("start.metadata_json"));
  }
  {
    RawClient client(*stub_, token_);
    trajbench::v1::RemoteStart start = Start();
    start.set_suite("no-such-suite");
    ASSERT_TRUE(client.Send(StartMessage(start)));
    const grpc::Status status = client.Finish();
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(status.error_message(), HasSubstr("start.suite"));
  }
}

TEST_F(RemoteEvaluateTest, SecondStartFailsTheSubmission) {
  StartServer();
  RawClient client(*stub_, token_);
  ASSERT_TRUE(client.Send(StartMessage(Start())));
  trajbench::v1::RemoteServerMessage message;
  ASSERT_TRUE(client.Read(message));
  ASSERT_TRUE(message.has_accepted());
  const int64_t id = message.accepted().submission_id();
  ASSERT_TRUE(client.Send(StartMessage(Start())));
  const grpc::Status status = client.Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(status.error_message(), HasSubstr("second start"));
  EXPECT_EQ(WaitSettled(id).status(), trajbench::v1::SUBMISSION_STATUS_FAILED);
}

TEST_F(RemoteEvaluateTest, MissingTokenIsUnauthenticated) {
  StartServer();
  RawClient client(*stub_, "");
  client.Send(StartMessage(Start()));
  EXPECT_EQ(client.Finish().error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(RemoteEvaluateTest, ServerCapsTheWindow) {
  StartServer(/*deadline_ms=*/5000, /*max_in_flight=*/2);
  ShiftingPredictor model(AllScenes(), GrowingOffset);
  const cli::RemoteEvalOutcome outcome = Evaluate(model, /*max_in_flight=*/1000);
  ASSERT_TRUE(outcome.status.ok()) << outcome.status.error_message();
  ASSERT_TRUE(outcome.accepted.has_value());
  EXPECT_EQ(outcome.accepted->max_in_flight(), 2);
}

}  // namespace
}  // namespace trajbench::rpc
