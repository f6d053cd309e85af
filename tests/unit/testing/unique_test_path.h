// UniqueTestPath(name): a path in the test temp directory that no other test (ctest runs them in
// parallel processes) and no other run uses: suite, test name and process id in the file name.
// Whatever the test creates at that path (a file or a directory, and a database's -wal / -shm /
// -journal companions) is removed when the test ends, after its fixture is gone, by a listener
// registered at the first call; a path asked for outside a test is left alone.
#ifndef TRAJBENCH_TESTS_UNIT_TESTING_UNIQUE_TEST_PATH_H_
#define TRAJBENCH_TESTS_UNIT_TESTING_UNIQUE_TEST_PATH_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"

namespace trajbench::test_paths {

class TestPathRemover : public ::testing::EmptyTestEventListener {
 public:
  static TestPathRemover& Instance() {
    static TestPathRemover* const remover = [] {
      auto* created = new TestPathRemover;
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
    for (const std::string& path : paths_) RemoveWithCompanions(path);
    paths_.clear();
  }
  static void RemoveWithCompanions(const std::string& path) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
      std::error_code ignored;
      std::filesystem::remove_all(path + suffix, ignored);
    }
  }

 private:
  std::mutex mutex_;
  std::vector<std::string> paths_;
};

inline std::string UniqueTestPath(const std::string& name) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string stem = test == nullptr ? std::string("none")
                                     : absl::StrCat(test->test_suite_name(), "_", test->name());
  std::replace(stem.begin(), stem.end(), '/', '_');
  const std::string path =
      absl::StrCat(::testing::TempDir(), "/", stem, "_", ::getpid(), "_", name);
  if (test != nullptr) TestPathRemover::Instance().Add(path);
  return path;
}

}  // namespace trajbench::test_paths

#endif  // TRAJBENCH_TESTS_UNIT_TESTING_UNIQUE_TEST_PATH_H_
