// A worker must not outlive its host: the host is SIGKILLed (no destructor runs) while its worker
// hangs inside predict (so the closed socket alone would not end it), and the worker must be gone
// shortly after (PR_SET_PDEATHSIG in the worker).
#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "server/plugin_host/plugin_host.h"
#include "tests/unit/plugin_host/fault_helpers.h"
#include "tests/unit/plugin_host/test_scene.h"

namespace trajbench::plugin_host {
namespace {

// Children of every thread of `pid` (workers are spawned from a helper thread).
std::vector<pid_t> ChildrenOf(pid_t pid) {
  std::vector<pid_t> children;
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task";
  DIR* dir = opendir(tasks.c_str());
  if (dir == nullptr) return children;
  while (dirent* entry = readdir(dir)) {
    if (entry->d_name[0] == '.') continue;
    std::ifstream file(tasks + "/" + entry->d_name + "/children");
    pid_t child = 0;
    while (file >> child) children.push_back(child);
  }
  closedir(dir);
  return children;
}

TEST(WorkerLifetimeTest, WorkerDiesWithItsHost) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t host = fork();
  ASSERT_GE(host, 0);
  if (host == 0) {
    close(ready[0]);
    PluginHostOptions options = FaultOptions(Isolation::kProcess, "hang");
    options.deadline = absl::Seconds(60);
    auto predictor = OpenPlugin(options);
    if (predictor.ok()) {
      std::thread([&] {
        (*predictor)->Predict(MakeTestScene(), MarginalRequest()).IgnoreError();
      }).detach();
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const char byte = predictor.ok() ? 1 : 0;
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    while (true) pause();
  }
  close(ready[1]);
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  close(ready[0]);
  ASSERT_EQ(byte, 1) << "the forked host could not open the plugin";
  const std::vector<pid_t> workers = ChildrenOf(host);
  ASSERT_EQ(workers.size(), 1u);
  kill(host, SIGKILL);
  ASSERT_EQ(waitpid(host, nullptr, 0), host);
  // The orphaned worker is killed and reaped by init; wait for its pid to vanish.
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  bool gone = false;
  while (!gone && std::chrono::steady_clock::now() < give_up) {
    std::ifstream stat("/proc/" + std::to_string(workers[0]) + "/stat");
    std::string pid, name, state;
    gone = !(stat >> pid >> name >> state) || state == "Z" || state == "X";
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "worker " << workers[0] << " outlived its host";
  if (!gone) kill(workers[0], SIGKILL);
}

}  // namespace
}  // namespace trajbench::plugin_host
