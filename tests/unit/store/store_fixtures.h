// Test helpers for the store: unique database paths, a store with one suite and one user, and
// results with a given number of metric rows.
//
// UniqueDbPath(name): a fresh database path unique per test and process; the database and its
// -wal / -shm files are removed when the test ends (tests/unit/testing/unique_test_path.h).
// ResultsWithMetrics(n): n "ood" rows named "m0".."m<n-1>" with value i, one split, one scene.
#ifndef TRAJBENCH_TESTS_UNIT_STORE_STORE_FIXTURES_H_
#define TRAJBENCH_TESTS_UNIT_STORE_STORE_FIXTURES_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <string>

#include "absl/strings/str_cat.h"
#include "server/store/store.h"
#include "tests/unit/testing/unique_test_path.h"

namespace trajbench::store::testing {

inline std::string UniqueDbPath(const std::string& name) {
  const std::string path = trajbench::test_paths::UniqueTestPath(name);
  trajbench::test_paths::TestPathRemover::RemoveWithCompanions(path);  // a stale earlier run's
  return path;
}

inline constexpr int64_t kNow = 1'700'000'000'000;  // a fixed wall clock, ms
inline constexpr const char* kSuite = "a2-to-wo-marginal";

inline NewSubmission PluginSubmission(int64_t user_id, const std::string& name,
                                      const std::string& suite = kSuite) {
  NewSubmission submission;
  submission.suite = suite;
  submission.user_id = user_id;
  submission.kind = SubmissionKind::kPlugin;
  submission.name = name;
  submission.version = "1";
  submission.trained_on = "a2-train";
  submission.parameter_count = 42;
  submission.plugin_sha256 = std::string(64, 'a');
  submission.plugin_path = "/plugins/" + name + ".so";
  submission.config_json = "{}";
  submission.metadata_json = "{\"paper\":\"x\"}";
  return submission;
}

inline SubmissionResults ResultsWithMetrics(int n) {
  SubmissionResults results;
  for (int i = 0; i < n; ++i) {
    results.metrics.push_back(
        MetricRow{"ood", absl::StrCat("m", i), static_cast<double>(i), std::nullopt, std::nullopt});
  }
  results.splits.push_back(SplitSummary{"id", "all", "a2-val", 10, 1, 2.0, 3.0, 0.5});
  results.scenes.push_back(SceneRow{"scene-1", false, "", 1.5, "{\"minADE6\":1.0}"});
  results.predict_ms_p50 = 2.0;
  results.predict_ms_p95 = 3.0;
  return results;
}

// A store at a fresh path with kSuite and one user "alice" (via a token); the user id in *user_id.
inline std::unique_ptr<Store> OpenWithUser(const std::string& path, int64_t* user_id) {
  absl::StatusOr<std::unique_ptr<Store>> store = Store::Open(path);
  EXPECT_TRUE(store.ok()) << store.status();
  if (!store.ok()) return nullptr;
  EXPECT_TRUE((*store)->UpsertSuite(kSuite, "{}").ok());
  absl::StatusOr<std::string> token = (*store)->CreateToken("alice", "laptop", kNow);
  EXPECT_TRUE(token.ok()) << token.status();
  absl::StatusOr<TokenInfo> info = (*store)->Authenticate(*token);
  EXPECT_TRUE(info.ok()) << info.status();
  *user_id = info.ok() ? info->user_id : 0;
  return *std::move(store);
}

}  // namespace trajbench::store::testing

#endif  // TRAJBENCH_TESTS_UNIT_STORE_STORE_FIXTURES_H_
