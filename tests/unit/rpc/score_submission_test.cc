// ScoreSubmission over a real gRPC server on loopback: a service that only scores, a store on a
// temporary database with one token, and the spool directories counted in a private TMPDIR.
#include "server/rpc/score_submission.h"

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/str_cat.h"
#include "clients/cli/app.h"
#include "clients/cli/score_command.h"
#include "clients/cli/score_remote_command.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_submission.h"
#include "datasets/argoverse2/sha256.h"
#include "server/scoring/score_pipeline.h"
#include "server/store/store.h"

namespace trajbench::rpc {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using trajbench::v1::ScoreSubmissionRequest;
using trajbench::v1::ScoreSubmissionResponse;

// The real samples: ../shared/data/wo/SOURCES.md (scenario 637f20cafde22ff8 and a Sim Agents
// submission of 32 rollouts for it) and ../shared/data/a2/SOURCES.md.
constexpr char kWoScenario[] = "../shared/data/wo/motion_data_one_scenario.tfrecord";
constexpr char kWoSubmission[] = "../shared/data/wo/test_submission.binproto";
constexpr char kA2Dir[] = "../shared/data/a2/0a1e6f0a-1817-4a98-b02e-db8c9327d151";
// The real submission is 2,077,034 bytes: it fits, and one byte more than the limit does not.
constexpr int64_t kUploadLimit = 4 << 20;

// Fixed at the first call, before TMPDIR (which TempDir() reads) is changed below.
const std::string& ProcessTempDir() {
  static const std::string dir =
      absl::StrCat(::testing::TempDir(), "/score_submission_test_", ::getpid());
  return dir;
}

// Every spool directory of this process goes to one private TMPDIR, set before any server
// thread runs.
class SpoolParentEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    fs::create_directories(SpoolParent());
    setenv("TMPDIR", SpoolParent().c_str(), 1);
  }
  void TearDown() override {
    std::error_code error;
    fs::remove_all(ProcessTempDir(), error);
  }
  static std::string SpoolParent() { return ProcessTempDir() + "/spool"; }
};

const ::testing::Environment* const kSpoolEnvironment =
    ::testing::AddGlobalTestEnvironment(new SpoolParentEnvironment);

int SpoolEntries() {
  return static_cast<int>(std::distance(
      fs::directory_iterator(SpoolParentEnvironment::SpoolParent()), fs::directory_iterator()));
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Scores with a limit of one call at a time and keeps the status every call ended with, as the
// handler returned it (a cancelled client never sees it).
class ScoreOnlyService final : public trajbench::v1::Benchmark::Service {
 public:
  explicit ScoreOnlyService(const ServerState* state) : state_(state) {}
  grpc::Status ScoreSubmission(grpc::ServerContext* context,
                               grpc::ServerReader<ScoreSubmissionRequest>* reader,
                               ScoreSubmissionResponse* response) override {
    grpc::Status status = HandleScoreSubmission(*state_, limit_, *context, *reader, *response);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ended_.push_back(status);
    }
    changed_.notify_all();
    return status;
  }

  ConcurrencyLimit& limit() { return limit_; }

  // The status of the `n`-th call (from 1) once it ended; UNKNOWN after 30 s without it.
  grpc::Status WaitForCall(size_t n) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!changed_.wait_for(lock, std::chrono::seconds(30), [&] { return ended_.size() >= n; })) {
      return grpc::Status(grpc::StatusCode::UNKNOWN, "the call did not end");
    }
    return ended_[n - 1];
  }

 private:
  const ServerState* state_;
  ConcurrencyLimit limit_{1};
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<grpc::Status> ended_;
};

ScoreSubmissionRequest HeaderMessage(const std::string& format, const std::string& truth) {
  ScoreSubmissionRequest message;
  message.mutable_header()->set_format(format);
  message.mutable_header()->set_truth(truth);
  return message;
}

ScoreSubmissionRequest FileMessage(const std::string& name, int64_t size, const std::string& sha) {
  ScoreSubmissionRequest message;
  message.mutable_file()->set_name(name);
  message.mutable_file()->set_size_bytes(size);
  message.mutable_file()->set_sha256(sha);
  return message;
}

ScoreSubmissionRequest ChunkMessage(const std::string& bytes) {
  ScoreSubmissionRequest message;
  message.set_chunk(bytes);
  return message;
}

class ScoreSubmissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = absl::StrCat(ProcessTempDir(), "/", test->name());
    fs::create_directories(root_);
    absl::StatusOr<std::unique_ptr<store::Store>> opened = store::Store::Open(root_ + "/store.db");
    ASSERT_TRUE(opened.ok()) << opened.status();
    store_ = std::move(*opened);
    absl::StatusOr<std::string> token = store_->CreateToken("alice", "score test", NowUnixMs());
    ASSERT_TRUE(token.ok()) << token.status();
    token_ = *token;
    config_.truth_sets = {{"wo-sample", "wo", {kWoScenario}}, {"a2-sample", "a2", {kA2Dir}}};
    options_.score_threads = 2;
    options_.max_score_upload_bytes = kUploadLimit;
    state_.options = &options_;
    state_.config = &config_;
    state_.store = store_.get();
    state_.stopping = &stopping_;
    service_ = std::make_unique<ScoreOnlyService>(&state_);
    grpc::ServerBuilder builder;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port_);
    builder.SetMaxReceiveMessageSize(options_.max_message_bytes);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    address_ = absl::StrCat("127.0.0.1:", port_);
    stub_ = trajbench::v1::Benchmark::NewStub(
        grpc::CreateChannel(address_, grpc::InsecureChannelCredentials()));
    spool_entries_before_ = SpoolEntries();
  }

  void TearDown() override {
    if (server_ != nullptr) server_->Shutdown();
    // Every call, whatever its outcome, removed its spool directory.
    EXPECT_EQ(SpoolEntries(), spool_entries_before_);
    server_.reset();
    stub_.reset();
    store_.reset();
    std::error_code error;
    fs::remove_all(root_, error);
  }

  // The messages as they are, the token unless `token` is empty; the spool is gone afterwards.
  grpc::Status SendRaw(const std::vector<ScoreSubmissionRequest>& messages,
                       const std::string& token) {
    grpc::ClientContext context;
    if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
    ScoreSubmissionResponse response;
    std::unique_ptr<grpc::ClientWriter<ScoreSubmissionRequest>> writer =
        stub_->ScoreSubmission(&context, &response);
    for (const ScoreSubmissionRequest& message : messages) {
      if (!writer->Write(message)) break;
    }
    writer->WritesDone();
    const grpc::Status status = writer->Finish();
    EXPECT_EQ(SpoolEntries(), spool_entries_before_);
    return status;
  }
  grpc::Status SendRaw(const std::vector<ScoreSubmissionRequest>& messages) {
    return SendRaw(messages, token_);
  }

  absl::StatusOr<ScoreSubmissionResponse> ScoreFiles(const std::string& format,
                                                     const std::string& truth,
                                                     const std::vector<std::string>& files) {
    cli::ScoreRemoteRequest request;
    request.token = token_;
    request.header.set_format(format);
    request.header.set_truth(truth);
    request.submission_paths = files;
    absl::StatusOr<ScoreSubmissionResponse> response = cli::ScoreRemotely(*stub_, request);
    EXPECT_EQ(SpoolEntries(), spool_entries_before_);
    return response;
  }

  // Expects INVALID_ARGUMENT whose message names `field`.
  void ExpectInvalid(const grpc::Status& status, const std::string& field) {
    EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
    EXPECT_THAT(status.error_message(), HasSubstr(field));
  }

  std::string root_;
  std::unique_ptr<store::Store> store_;
  std::string token_;
  ServerOptions options_;
  suites::ServerConfig config_;
  std::atomic<bool> stopping_{false};
  ServerState state_;
  std::unique_ptr<ScoreOnlyService> service_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  std::string address_;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub_;
  int spool_entries_before_ = 0;
};

bool WoSamplesPresent() { return fs::exists(kWoScenario) && fs::exists(kWoSubmission); }

TEST_F(ScoreSubmissionTest, RealSimAgentsSubmissionScoresAsTheLocalPipeline) {
  if (!WoSamplesPresent())
    GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  scoring::ScoreOptions local_options;
  local_options.format = scoring::ScoreFormat::kWaymoSimAgents;
  local_options.truth_paths = {kWoScenario};
  local_options.submission_paths = {kWoSubmission};
  absl::StatusOr<scoring::ScoreResult> local = scoring::RunScore(local_options);
  ASSERT_TRUE(local.ok()) << local.status();

  absl::StatusOr<ScoreSubmissionResponse> remote =
      ScoreFiles("waymo-sim-agents", "wo-sample", {kWoSubmission});
  ASSERT_TRUE(remote.ok()) << remote.status();
  EXPECT_EQ(remote->truth(), "wo-sample");
  EXPECT_EQ(remote->config(), "2025");  // the pipeline's default when the header leaves it empty
  EXPECT_EQ(remote->scenarios(), 1);
  EXPECT_EQ(remote->truth_scenarios(), 1);
  EXPECT_EQ(remote->missing_scenarios(), 0);
  ASSERT_EQ(remote->metrics_size(), static_cast<int>(local->metrics.size()));
  for (const trajbench::v1::MetricValue& metric : remote->metrics()) {
    ASSERT_EQ(local->metrics.count(metric.name()), 1u) << metric.name();
    // The same bytes and the same scene: the same float32 computation, bit for bit.
    EXPECT_EQ(metric.value(), local->metrics.at(metric.name())) << metric.name();
    ASSERT_TRUE(metric.has_interval()) << metric.name();
    EXPECT_EQ(metric.ci_low(), local->intervals.at(metric.name()).first);
    EXPECT_EQ(metric.ci_high(), local->intervals.at(metric.name()).second);
  }
  absl::StatusOr<scoring::ScoreResult> as_result = cli::ScoreResultFromResponse(*remote);
  ASSERT_TRUE(as_result.ok()) << as_result.status();
  const double metametric = as_result->metrics.at("metametric");
  // A weighted sum of likelihoods in (0, 1] with weights summing to 1 (reference/waymo.md
  // section 4); the sample's rollouts are far from a perfect 1.
  EXPECT_GT(metametric, 0.0);
  EXPECT_LT(metametric, 1.0);
  // One scenario: every bootstrap replicate draws it, so the interval is the value itself.
  EXPECT_EQ(as_result->intervals.at("metametric").first, metametric);
  EXPECT_EQ(as_result->intervals.at("metametric").second, metametric);
  EXPECT_EQ(cli::FormatScoreTable(*as_result), cli::FormatScoreTable(*local));
}

TEST_F(ScoreSubmissionTest, ScoreRemoteCommandPrintsTheLocalTable) {
  if (!WoSamplesPresent())
    GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  scoring::ScoreOptions local_options;
  local_options.format = scoring::ScoreFormat::kWaymoSimAgents;
  local_options.truth_paths = {kWoScenario};
  local_options.submission_paths = {kWoSubmission};
  local_options.config = "2024";
  absl::StatusOr<scoring::ScoreResult> local = scoring::RunScore(local_options);
  ASSERT_TRUE(local.ok()) << local.status();

  std::vector<std::string> arguments = {
      "trajbench", "score-remote", "--server",         address_,     "--token",
      token_,      "--format",     "waymo-sim-agents", "--truth",    "wo-sample",
      "--config",  "2024",         "--submission",     kWoSubmission};
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  ::testing::internal::CaptureStdout();
  const int exit_code = cli::RunApp(static_cast<int>(argv.size()), argv.data());
  const std::string output = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(exit_code, 0);
  EXPECT_EQ(output, cli::FormatScoreTable(*local));
}

TEST_F(ScoreSubmissionTest, A2ParquetScoresAsTheLocalPipeline) {
  if (!fs::exists(kA2Dir)) GTEST_SKIP() << "skipped: the A2 sample is absent";
  absl::StatusOr<scene::RawScene> raw = argoverse2::ReadA2ScenarioDir(kA2Dir);
  ASSERT_TRUE(raw.ok()) << raw.status();
  // The focal track's forecast: world 0 (p 0.3) the logged future (A2 steps 50..109), world 1
  // (p 0.7) the same shifted by (3, 4) m, i.e. 5 m off at every step.
  argoverse2::A2ScenarioForecast forecast;
  forecast.scenario_id = raw->scenario_id;
  forecast.probabilities = {0.3, 0.7};
  argoverse2::A2TrackForecast& track = forecast.tracks.emplace_back();
  const scene::RawTrack& focal = raw->tracks[static_cast<size_t>(raw->focal_track_index)];
  track.track_id = focal.native_id;
  for (const double shift : {0.0, 1.0}) {
    std::vector<double> x, y;
    for (int step = 50; step < 110; ++step) {
      x.push_back(focal.states[static_cast<size_t>(step)].x + 3.0 * shift);
      y.push_back(focal.states[static_cast<size_t>(step)].y + 4.0 * shift);
    }
    track.x.push_back(x);
    track.y.push_back(y);
  }
  argoverse2::A2Submission submission;
  submission.scenarios.push_back(forecast);
  const std::string path = root_ + "/forecast.parquet";
  ASSERT_TRUE(argoverse2::WriteA2Submission(submission, path).ok());

  scoring::ScoreOptions local_options;
  local_options.format = scoring::ScoreFormat::kArgoverse2;
  local_options.truth_paths = {kA2Dir};
  local_options.submission_paths = {path};
  absl::StatusOr<scoring::ScoreResult> local = scoring::RunScore(local_options);
  ASSERT_TRUE(local.ok()) << local.status();
  absl::StatusOr<ScoreSubmissionResponse> remote = ScoreFiles("a2", "a2-sample", {path});
  ASSERT_TRUE(remote.ok()) << remote.status();
  absl::StatusOr<scoring::ScoreResult> as_result = cli::ScoreResultFromResponse(*remote);
  ASSERT_TRUE(as_result.ok()) << as_result.status();
  EXPECT_EQ(as_result->scenarios, 1);
  EXPECT_EQ(as_result->metrics, local->metrics);
  EXPECT_EQ(as_result->intervals, local->intervals);
  // The best world is exact; the most probable one is 5 m off everywhere; brier-minFDE is
  // 0 + (1 - 0.3)^2.
  EXPECT_NEAR(as_result->metrics.at("minADE6"), 0.0, 1e-9);
  EXPECT_NEAR(as_result->metrics.at("minFDE1"), 5.0, 1e-9);
  EXPECT_NEAR(as_result->metrics.at("a2.brierMinFDE6"), 0.49, 1e-9);
}

TEST_F(ScoreSubmissionTest, PipelineErrorKeepsItsCodeAndNamesTheUploadedFiles) {
  if (!WoSamplesPresent())
    GTEST_SKIP() << "skipped: the WO sample scenario or submission is absent";
  const std::string copy = root_ + "/copy.binproto";
  WriteFile(copy, ReadFile(kWoSubmission));
  absl::StatusOr<ScoreSubmissionResponse> remote =
      ScoreFiles("waymo-sim-agents", "wo-sample", {kWoSubmission, copy});
  // The pipeline's InvalidArgument for a scenario in two shards, naming both as the client
  // sent them (the server's spool directory taken out).
  ASSERT_FALSE(remote.ok());
  EXPECT_EQ(remote.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(remote.status().message()),
              HasSubstr("637f20cafde22ff8' occurs twice in the submission: "
                        "test_submission.binproto and copy.binproto"));
}

TEST_F(ScoreSubmissionTest, HeaderFieldsAreChecked) {
  ExpectInvalid(SendRaw({FileMessage("a.binproto", 0, "")}), "header");
  ExpectInvalid(SendRaw({HeaderMessage("waymo", "wo-sample")}), "header.format");
  ExpectInvalid(SendRaw({HeaderMessage("waymo-sim-agents", "wo-test")}), "header.truth");
  // An A2 submission is not scored against WO truth.
  ExpectInvalid(SendRaw({HeaderMessage("a2", "wo-sample")}), "header.truth");
  ScoreSubmissionRequest subset = HeaderMessage("waymo-sim-agents", "wo-sample");
  subset.mutable_header()->set_subset("c100");
  ExpectInvalid(SendRaw({subset}), "header.subset");
  ScoreSubmissionRequest config = HeaderMessage("waymo-sim-agents", "wo-sample");
  config.mutable_header()->set_config("2019");
  ExpectInvalid(SendRaw({config}), "header.config");
  ExpectInvalid(SendRaw({HeaderMessage("waymo-sim-agents", "wo-sample"),
                         HeaderMessage("waymo-sim-agents", "wo-sample")}),
                "header");
  ExpectInvalid(SendRaw({HeaderMessage("waymo-sim-agents", "wo-sample")}), "file");
  ExpectInvalid(SendRaw({HeaderMessage("waymo-sim-agents", "wo-sample"), ChunkMessage("abc")}),
                "chunk");
}

TEST_F(ScoreSubmissionTest, FileSizesAndHashesAreChecked) {
  const ScoreSubmissionRequest header = HeaderMessage("waymo-sim-agents", "wo-sample");
  const std::string sha_abc = argoverse2::Sha256Hex("abc");
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", 3, sha_abc), ChunkMessage("abd")}),
                "file.sha256");
  // Fewer bytes than announced, then more.
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", 5, sha_abc), ChunkMessage("abc")}),
                "file.size_bytes");
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", 2, sha_abc), ChunkMessage("abc")}),
                "file.size_bytes");
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", -1, sha_abc)}), "file.size_bytes");
  // Over the server's limit, alone or together with an earlier file; refused at the
  // announcement, the bytes that follow are never read.
  const grpc::Status over = SendRaw({header, FileMessage("a.binproto", kUploadLimit + 1, ""),
                                     ChunkMessage(std::string(1 << 16, 'x'))});
  ExpectInvalid(over, "file.size_bytes");
  EXPECT_THAT(over.error_message(), HasSubstr(absl::StrCat(kUploadLimit)));
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", 3, sha_abc), ChunkMessage("abc"),
                         FileMessage("b.binproto", kUploadLimit - 2, "")}),
                "file.size_bytes");
}

TEST_F(ScoreSubmissionTest, FileNamesAreSanitised) {
  const ScoreSubmissionRequest header = HeaderMessage("waymo-sim-agents", "wo-sample");
  const std::string sha_empty = argoverse2::Sha256Hex("");
  for (const std::string& name : {std::string(), std::string(".."), std::string("../a.binproto"),
                                  std::string("sub/a.binproto"), std::string(256, 'a')}) {
    ExpectInvalid(SendRaw({header, FileMessage(name, 0, sha_empty)}), "file.name");
  }
  ExpectInvalid(SendRaw({header, FileMessage("a.binproto", 0, sha_empty),
                         FileMessage("a.binproto", 0, sha_empty)}),
                "file.name");
  // Nothing escaped the spool directory.
  EXPECT_FALSE(fs::exists(fs::path(SpoolParentEnvironment::SpoolParent()) / "a.binproto"));
}

TEST_F(ScoreSubmissionTest, CallsWithoutAValidTokenAreRefused) {
  const ScoreSubmissionRequest header = HeaderMessage("waymo-sim-agents", "wo-sample");
  EXPECT_EQ(SendRaw({header}, "").error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(SendRaw({header}, "tb_not_a_token").error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

// The service allows one score at a time: while the only place is taken a call is refused with
// RESOURCE_EXHAUSTED before its upload is read; once it is given back the same call gets as far as
// the upload check ("file": no file follows the header).
TEST_F(ScoreSubmissionTest, CallsBeyondTheConcurrencyLimitAreRefused) {
  const ScoreSubmissionRequest header = HeaderMessage("waymo-sim-agents", "wo-sample");
  {
    std::optional<ConcurrencyLimit::Slot> held = service_->limit().TryAcquire();
    ASSERT_TRUE(held.has_value());
    const grpc::Status refused = SendRaw({header});
    EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED)
        << refused.error_message();
    EXPECT_THAT(refused.error_message(), HasSubstr("1 scores"));
  }
  ExpectInvalid(SendRaw({header}), "file");
}

// A client that cancels while its upload is open: the handler ends with CANCELLED (not with the
// size check of the unfinished file, nor by scoring it) and its spool directory is gone.
TEST_F(ScoreSubmissionTest, ClientCancellationEndsTheCallWithCancelled) {
  const std::string spooled =
      (fs::path(SpoolParentEnvironment::SpoolParent()) / "trajbench_score_").string();
  grpc::ClientContext context;
  context.AddMetadata("authorization", "Bearer " + token_);
  ScoreSubmissionResponse response;
  std::unique_ptr<grpc::ClientWriter<ScoreSubmissionRequest>> writer =
      stub_->ScoreSubmission(&context, &response);
  ASSERT_TRUE(writer->Write(HeaderMessage("waymo-sim-agents", "wo-sample")));
  ASSERT_TRUE(writer->Write(FileMessage("a.binproto", 6, argoverse2::Sha256Hex("abcdef"))));
  ASSERT_TRUE(writer->Write(ChunkMessage("abc")));
  // The server has taken the file announcement once its spool holds the file.
  bool announced = false;
  for (int attempt = 0; attempt < 300 && !announced; ++attempt) {
    for (const fs::directory_entry& entry :
         fs::directory_iterator(SpoolParentEnvironment::SpoolParent())) {
      if (fs::exists(entry.path() / "a.binproto")) announced = true;
    }
    if (!announced) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(announced) << "no spooled a.binproto under " << spooled;
  context.TryCancel();
  EXPECT_EQ(writer->Finish().error_code(), grpc::StatusCode::CANCELLED);
  const grpc::Status ended = service_->WaitForCall(1);
  EXPECT_EQ(ended.error_code(), grpc::StatusCode::CANCELLED) << ended.error_message();
  EXPECT_EQ(SpoolEntries(), spool_entries_before_);
}

}  // namespace
}  // namespace trajbench::rpc
