// A thread that lives as long as its owner and runs the tasks given to Run, one at a time, while
// the caller waits. Worker processes are spawned from it because PR_SET_PDEATHSIG fires when the
// *thread* that created the child exits: a worker spawned from a short-lived runner thread would
// be killed with that thread, while one spawned here lives until the predictor is destroyed.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_SPAWN_THREAD_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_SPAWN_THREAD_H_

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace trajbench::plugin_host {

class SpawnThread {
 public:
  SpawnThread();
  ~SpawnThread();
  SpawnThread(const SpawnThread&) = delete;
  SpawnThread& operator=(const SpawnThread&) = delete;

  // Runs `task` on the thread and returns when it has finished. Safe to call from any thread.
  void Run(const std::function<void()>& task);

 private:
  void Loop();

  std::mutex call_mutex_;  // one Run at a time
  std::mutex mutex_;
  std::condition_variable changed_;
  const std::function<void()>* task_ = nullptr;
  bool done_ = false;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_SPAWN_THREAD_H_
