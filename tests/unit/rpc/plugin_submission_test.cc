// SubmitPlugin (HandleSubmitPlugin) over a real gRPC server on loopback: a service that only
// takes plugin submissions, the toy suite of rpc_test_bench.h, a store with one token, and the
// plugin directory inspected after every call. Each test's directory is removed at its end.
#include "server/rpc/plugin_submission.h"

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/sha256.h"
#include "server/store/store.h"
#include "server/suites/suite_config.h"
#include "tests/unit/rpc/rpc_test_bench.h"

namespace trajbench::rpc {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using trajbench::v1::SubmitPluginRequest;
using trajbench::v1::SubmitPluginResponse;

class SubmitOnlyService final : public trajbench::v1::Benchmark::Service {
 public:
  explicit SubmitOnlyService(const ServerState* state) : state_(state) {}
  grpc::Status SubmitPlugin(grpc::ServerContext* context,
                            grpc::ServerReader<SubmitPluginRequest>* reader,
                            SubmitPluginResponse* response) override {
    return HandleSubmitPlugin(*state_, *context, *reader, *response, [this] { ++queued_; });
  }
  int queued() const { return queued_.load(); }

 private:
  const ServerState* state_;
  std::atomic<int> queued_{0};
};

class PluginSubmissionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    bench_ = testing::MakeBench();
    absl::StatusOr<suites::ServerConfig> config = suites::LoadServerConfig(bench_.config_path);
    ASSERT_TRUE(config.ok()) << config.status();
    config_ = std::move(*config);
    absl::StatusOr<std::unique_ptr<store::Store>> opened = store::Store::Open(bench_.db_path);
    ASSERT_TRUE(opened.ok()) << opened.status();
    store_ = std::move(*opened);
    for (const suites::SuiteConfig& suite : config_.suites) {
      ASSERT_TRUE(store_->UpsertSuite(suite.name, suites::SuiteConfigToJson(suite)).ok());
    }
    absl::StatusOr<std::string> token = store_->CreateToken("alice", "submit test", NowUnixMs());
    ASSERT_TRUE(token.ok()) << token.status();
    token_ = *token;
    options_ = testing::OptionsFor(bench_);
    state_.options = &options_;
    state_.config = &config_;
    state_.store = store_.get();
    state_.stopping = &stopping_;
    service_ = std::make_unique<SubmitOnlyService>(&state_);
    grpc::ServerBuilder builder;
    int port = 0;
    builder.AddListeningPort("127.0.0.1:0", grpc::InsecureServerCredentials(), &port);
    builder.SetMaxReceiveMessageSize(options_.max_message_bytes);
    builder.RegisterService(service_.get());
    server_ = builder.BuildAndStart();
    ASSERT_NE(server_, nullptr);
    stub_ = testing::Connect(port);
  }

  void TearDown() override {
    if (server_ != nullptr) server_->Shutdown();
    server_.reset();
    stub_.reset();
    store_.reset();
    std::error_code error;
    fs::remove_all(bench_.dir, error);
  }

  grpc::Status Submit(const testing::Upload& upload, SubmitPluginResponse& response) {
    return testing::Submit(*stub_, token_, upload, response);
  }

  // The file names in <data_dir>/plugins, temporary ones included; empty when it does not exist.
  std::vector<std::string> PluginFiles() const {
    std::vector<std::string> names;
    const fs::path directory = fs::path(bench_.data_dir) / "plugins";
    std::error_code error;
    for (fs::directory_iterator it(directory, error), end; !error && it != end; ++it) {
      names.push_back(it->path().filename().string());
    }
    return names;
  }

  // An upload whose bytes are not a shared library: its probe fails.
  static testing::Upload NotALibrary() {
    testing::Upload upload = testing::UploadOf(testing::PluginPath("constant_velocity"));
    upload.bytes = "this is not an ELF file";
    upload.header.set_size_bytes(static_cast<int64_t>(upload.bytes.size()));
    upload.header.set_sha256(argoverse2::Sha256Hex(upload.bytes));
    return upload;
  }

  testing::Bench bench_;
  suites::ServerConfig config_;
  std::unique_ptr<store::Store> store_;
  std::string token_;
  ServerOptions options_;
  std::atomic<bool> stopping_{false};
  ServerState state_;
  std::unique_ptr<SubmitOnlyService> service_;
  std::unique_ptr<grpc::Server> server_;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub_;
};

// A bundled plugin is queued; its library is kept under its sha256 with the bytes sent, nothing
// else (no temporary file) is left in the directory, and the row points at the file.
TEST_F(PluginSubmissionTest, AValidPluginIsStoredUnderItsSha256AndQueued) {
  const testing::Upload upload = testing::UploadOf(testing::PluginPath("constant_velocity"));
  SubmitPluginResponse response;
  const grpc::Status status = Submit(upload, response);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(response.status(), trajbench::v1::SUBMISSION_STATUS_QUEUED);
  EXPECT_EQ(service_->queued(), 1);
  const std::string sha256 = upload.header.sha256();
  EXPECT_THAT(PluginFiles(), ElementsAre(sha256 + ".so"));
  const std::string path = PluginFilePath(bench_.data_dir, sha256);
  EXPECT_EQ(testing::ReadBytes(path), upload.bytes);
  EXPECT_EQ(fs::status(path).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
  absl::StatusOr<store::Submission> row = store_->GetSubmission(response.submission_id());
  ASSERT_TRUE(row.ok()) << row.status();
  EXPECT_EQ(row->plugin_path, path);
  EXPECT_EQ(row->plugin_sha256, sha256);
}

// With max_concurrent 1 and one submission queued, a second upload is refused before its bytes
// are stored: the directory still holds the first library only, and nothing was queued.
TEST_F(PluginSubmissionTest, LimitsAreCheckedBeforeTheLibraryIsStored) {
  options_.limits.max_concurrent = 1;
  const testing::Upload first = testing::UploadOf(testing::PluginPath("constant_velocity"));
  SubmitPluginResponse response;
  ASSERT_TRUE(Submit(first, response).ok());
  const testing::Upload second = testing::UploadOf(testing::PluginPath("poly_kalman"));
  ASSERT_NE(second.header.sha256(), first.header.sha256());
  const grpc::Status refused = Submit(second, response);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << refused.error_message();
  EXPECT_THAT(refused.error_message(), HasSubstr("max_concurrent"));
  EXPECT_THAT(PluginFiles(), ElementsAre(first.header.sha256() + ".so"));
  EXPECT_EQ(service_->queued(), 1);
}

// A library whose probe fails and that no submission references is removed again.
TEST_F(PluginSubmissionTest, AFailedProbeRemovesTheUnreferencedLibrary) {
  SubmitPluginResponse response;
  const grpc::Status status = Submit(NotALibrary(), response);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << status.error_message();
  EXPECT_THAT(status.error_message(), HasSubstr("plugin: "));
  EXPECT_THAT(PluginFiles(), IsEmpty());
  EXPECT_EQ(service_->queued(), 0);
}

// The same bytes already belong to a submission (its row names the sha256): the failed probe of
// a new upload keeps the file that submission needs.
TEST_F(PluginSubmissionTest, AFailedProbeKeepsALibraryAnotherSubmissionReferences) {
  const testing::Upload upload = NotALibrary();
  const std::string path = PluginFilePath(bench_.data_dir, upload.header.sha256());
  absl::StatusOr<store::TokenInfo> token = store_->Authenticate(token_);
  ASSERT_TRUE(token.ok()) << token.status();
  store::NewSubmission earlier;
  earlier.suite = testing::kSuite;
  earlier.user_id = token->user_id;
  earlier.name = "earlier";
  earlier.plugin_sha256 = upload.header.sha256();
  earlier.plugin_path = path;
  ASSERT_TRUE(store_->CreateSubmission(earlier, options_.limits, NowUnixMs()).ok());
  SubmitPluginResponse response;
  EXPECT_EQ(Submit(upload, response).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(PluginFiles(), ElementsAre(upload.header.sha256() + ".so"));
  EXPECT_EQ(testing::ReadBytes(path), upload.bytes);
}

// Uploads that break off short of the announced size or hash to another value leave nothing in
// the plugin directory (the temporary file is removed) and name the field.
TEST_F(PluginSubmissionTest, ARejectedUploadLeavesNoFile) {
  testing::Upload short_upload = testing::UploadOf(testing::PluginPath("constant_velocity"));
  short_upload.header.set_size_bytes(short_upload.header.size_bytes() + 1);
  SubmitPluginResponse response;
  const grpc::Status short_status = Submit(short_upload, response);
  EXPECT_EQ(short_status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(short_status.error_message(), HasSubstr("chunk"));
  EXPECT_THAT(PluginFiles(), IsEmpty());

  testing::Upload wrong_hash = testing::UploadOf(testing::PluginPath("constant_velocity"));
  wrong_hash.header.set_sha256(argoverse2::Sha256Hex("something else"));
  const grpc::Status hash_status = Submit(wrong_hash, response);
  EXPECT_EQ(hash_status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(hash_status.error_message(), HasSubstr("header.sha256"));
  EXPECT_THAT(PluginFiles(), IsEmpty());
  EXPECT_EQ(service_->queued(), 0);
}

}  // namespace
}  // namespace trajbench::rpc
