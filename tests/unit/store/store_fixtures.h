// Test helpers for the store: unique database paths, a store with one suite and one user, and
// results with a given number of metric rows.
//
// UniqueDbPath(name): a path in the test temp directory that no other test (ctest runs them in
// parallel processes) and no other run uses: suite, test name and process id in the file name.
// The database file and its -wal / -shm companions are removed when the test ends (a listener
// registered at the first call), so that the temp directory does not fill up.
// ResultsWithMetrics(n): n "ood" rows named "m0".."m<n-1>" with value i, one split, one scene.
#ifndef TRAJBENCH_TESTS_UNIT_STORE_STORE_FIXTURES_H_
#define TRAJBENCH_TESTS_UNIT_STORE_STORE_FIXTURES_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "server/store/store.h"

namespace trajbench::store::testing {

inline void RemoveDatabaseFiles(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::remove(absl::StrCat(path, suffix).c_str());
}

// Removes, at the end of every test, the databases the test asked UniqueDbPath for.
class DatabaseRemover : public ::testing::EmptyTestEventListener {
 public:
  static DatabaseRemover& Instance() {
    static DatabaseRemover* const remover = [] {
      auto* created = new DatabaseRemover;
      ::testing::UnitTest::GetInstance()->listeners().Append(created);
      return created;
    }();
    return *remover;
  }
  void Add(const std::string& path) {
    std::lock_guard<std::mutex> lock(mutex_);
    paths_.push_back(path);
  }
  void OnTestEnd(const ::testing::TestInfo&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& path : paths_) RemoveDatabaseFiles(path);
    paths_.clear();
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> paths_;
};

inline std::string UniqueDbPath(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string stem = test == nullptr ? std::string("none")
                                     : absl::StrCat(test->test_suite_name(), "_", test->name());
  std::replace(stem.begin(), stem.end(), '/', '_');
  const std::string path =
      absl::StrCat(::testing::TempDir(), "/", stem, "_", ::getpid(), "_", name);
  RemoveDatabaseFiles(path);
  DatabaseRemover::Instance().Add(path);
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
