#include "server/plugin_host/spawn_thread.h"

namespace trajbench::plugin_host {

SpawnThread::SpawnThread() : thread_([this] { Loop(); }) {}

SpawnThread::~SpawnThread() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SpawnThread::Run(const std::function<void()>& task) {
  std::lock_guard<std::mutex> call(call_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  done_ = false;
  changed_.notify_all();
  changed_.wait(lock, [&] { return done_; });
  task_ = nullptr;
}

void SpawnThread::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || (task_ != nullptr && !done_); });
    if (stop_) return;
    const std::function<void()>* task = task_;
    lock.unlock();
    (*task)();
    lock.lock();
    done_ = true;
    changed_.notify_all();
  }
}

}  // namespace trajbench::plugin_host
