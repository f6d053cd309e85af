// Authentication, per-user limits and request validation of the benchmark service, against a
// real server on loopback.
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "absl/strings/match.h"
#include "tests/unit/rpc/rpc_test_bench.h"

namespace trajbench::rpc {
namespace {

using testing::Bench;
using testing::Upload;

class ServiceAuthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    bench_ = testing::MakeBench();
    token_ = testing::CreateToken(bench_.db_path, "alice");
    ServerOptions options = testing::OptionsFor(bench_);
    options.limits.max_concurrent = 1;
    options.max_plugin_bytes = 16 << 20;
    server_ = testing::StartServer(options);
    ASSERT_NE(server_, nullptr);
    stub_ = testing::Connect(server_->port());
  }

  // Submits `upload` with the test token and expects `code` with a message containing `field`.
  void ExpectRefused(const Upload& upload, grpc::StatusCode code, const std::string& field,
                     bool send_header = true) {
    trajbench::v1::SubmitPluginResponse response;
    const grpc::Status status = testing::Submit(*stub_, token_, upload, response, send_header);
    EXPECT_EQ(status.error_code(), code) << status.error_message();
    EXPECT_TRUE(absl::StrContains(status.error_message(), field))
        << "'" << status.error_message() << "' does not name " << field;
  }

  Bench bench_;
  std::string token_;
  std::unique_ptr<BenchmarkServer> server_;
  std::unique_ptr<trajbench::v1::Benchmark::Stub> stub_;
};

TEST_F(ServiceAuthTest, WritesNeedAValidToken) {
  const Upload upload = testing::UploadOf(testing::PluginPath("constant_velocity"));
  trajbench::v1::SubmitPluginResponse response;
  EXPECT_EQ(testing::Submit(*stub_, "", upload, response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(testing::Submit(*stub_, "tb_0123", upload, response).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
}

TEST_F(ServiceAuthTest, RevokedTokenIsPermissionDenied) {
  const std::string revoked = testing::CreateToken(bench_.db_path, "bob", "to-revoke");
  {
    auto db = store::Store::Open(bench_.db_path);
    ASSERT_TRUE(db.ok()) << db.status();
    auto tokens = (*db)->ListTokens();
    ASSERT_TRUE(tokens.ok()) << tokens.status();
    for (const store::TokenInfo& token : *tokens) {
      if (token.label == "to-revoke") {
        ASSERT_TRUE((*db)->RevokeToken(token.token_id).ok());
      }
    }
  }
  const Upload upload = testing::UploadOf(testing::PluginPath("constant_velocity"));
  trajbench::v1::SubmitPluginResponse response;
  EXPECT_EQ(testing::Submit(*stub_, revoked, upload, response).error_code(),
            grpc::StatusCode::PERMISSION_DENIED);
}

TEST_F(ServiceAuthTest, ReadsArePublic) {
  grpc::ClientContext suites_context;
  trajbench::v1::ListSuitesResponse suites;
  ASSERT_TRUE(stub_->ListSuites(&suites_context, {}, &suites).ok());
  ASSERT_EQ(suites.suites_size(), 1);
  EXPECT_EQ(suites.suites(0).name(), testing::kSuite);
  EXPECT_EQ(suites.suites(0).headline_metric(), "ood.minFDE6");
  EXPECT_EQ(suites.suites(0).scenes_id(), testing::kIdScenes);
  EXPECT_EQ(suites.suites(0).scenes_ood(), testing::kOodScenes);

  grpc::ClientContext board_context;
  trajbench::v1::GetLeaderboardRequest request;
  request.set_suite(testing::kSuite);
  trajbench::v1::Leaderboard board;
  ASSERT_TRUE(stub_->GetLeaderboard(&board_context, request, &board).ok());
  EXPECT_EQ(board.metric(), "ood.minFDE6");
  EXPECT_EQ(board.order(), "asc");
  EXPECT_EQ(board.total(), 0);

  grpc::ClientContext list_context;
  trajbench::v1::ListSubmissionsResponse list;
  EXPECT_TRUE(stub_->ListSubmissions(&list_context, {}, &list).ok());
}

// max_concurrent 1: the first submission is queued or running, the second is refused.
TEST_F(ServiceAuthTest, ConcurrentLimitIsResourceExhausted) {
  const Upload upload =
      testing::UploadOf(testing::PluginPath("fault"), R"({"mode": "slow", "sleep_ms": 2000})");
  trajbench::v1::SubmitPluginResponse response;
  const grpc::Status first = testing::Submit(*stub_, token_, upload, response);
  ASSERT_TRUE(first.ok()) << first.error_message();
  EXPECT_EQ(response.status(), trajbench::v1::SUBMISSION_STATUS_QUEUED);
  ExpectRefused(upload, grpc::StatusCode::RESOURCE_EXHAUSTED, "");
}

TEST_F(ServiceAuthTest, MalformedUploadsNameTheField) {
  const Upload good = testing::UploadOf(testing::PluginPath("constant_velocity"));
  ExpectRefused(good, grpc::StatusCode::INVALID_ARGUMENT, "header", /*send_header=*/false);

  Upload sha = good;
  sha.header.set_sha256(std::string(64, '0'));
  ExpectRefused(sha, grpc::StatusCode::INVALID_ARGUMENT, "header.sha256");

  Upload short_sha = good;
  short_sha.header.set_sha256(std::string(63, 'a'));
  ExpectRefused(short_sha, grpc::StatusCode::INVALID_ARGUMENT, "63 hex digits, 64 expected");

  Upload more = good;
  more.header.set_size_bytes(more.header.size_bytes() - 1);
  ExpectRefused(more, grpc::StatusCode::INVALID_ARGUMENT, "chunk");

  Upload too_big = good;
  too_big.header.set_size_bytes(17 << 20);
  ExpectRefused(too_big, grpc::StatusCode::INVALID_ARGUMENT, "header.size_bytes");

  Upload suite = good;
  suite.header.set_suite("no-such-suite");
  ExpectRefused(suite, grpc::StatusCode::INVALID_ARGUMENT, "header.suite");

  Upload metadata = good;
  metadata.header.set_metadata_json("[1, 2]");
  ExpectRefused(metadata, grpc::StatusCode::INVALID_ARGUMENT, "header.metadata_json");

  Upload config = good;
  config.header.set_config_json("{not json");
  ExpectRefused(config, grpc::StatusCode::INVALID_ARGUMENT, "header.config_json");
}

TEST_F(ServiceAuthTest, NonPluginFileIsRefused) {
  Upload text = testing::UploadOf(bench_.config_path);
  ExpectRefused(text, grpc::StatusCode::INVALID_ARGUMENT, "plugin");
}

TEST_F(ServiceAuthTest, PluginWithoutTheSuitesTaskIsFailedPrecondition) {
  // sim_sampler serves only the sim-agents task; the suite is marginal.
  const Upload upload = testing::UploadOf(testing::PluginPath("sim_sampler"));
  ExpectRefused(upload, grpc::StatusCode::FAILED_PRECONDITION, "marginal");
}

TEST_F(ServiceAuthTest, MalformedLeaderboardRequestsNameTheField) {
  const auto query = [&](int limit, const std::string& metric, const std::string& order,
                         const std::string& suite) {
    grpc::ClientContext context;
    trajbench::v1::GetLeaderboardRequest request;
    request.set_suite(suite);
    request.set_limit(limit);
    request.set_metric(metric);
    request.set_order(order);
    trajbench::v1::Leaderboard board;
    return stub_->GetLeaderboard(&context, request, &board);
  };
  grpc::Status status = query(-1, "", "", testing::kSuite);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "limit")) << status.error_message();
  status = query(0, "ood.noSuchMetric", "", testing::kSuite);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "metric")) << status.error_message();
  status = query(0, "sideways.minFDE6", "", testing::kSuite);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "metric")) << status.error_message();
  status = query(0, "", "upwards", testing::kSuite);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_TRUE(absl::StrContains(status.error_message(), "order")) << status.error_message();
  status = query(0, "", "", "no-such-suite");
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
}

}  // namespace
}  // namespace trajbench::rpc
