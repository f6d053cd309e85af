// A producer and a pool of worker threads joined by a bounded queue, so that a long input (e.g. a
// 30 GB submission archive) is processed with a fixed amount of work in flight.
//
// RunProducerWorkers(threads, capacity, produce, work) starts `threads` workers, then calls
// `produce(push)` on the calling thread. `push(item)` blocks while `capacity` items wait, and
// returns false once the run is stopping (then the producer should return). Each worker pops items
// and calls `work(item)`. The first error, from the producer or from any worker, stops the run:
// items still queued are dropped, the producer's next push returns false, and that error is
// returned once every thread has finished. `work` is called concurrently from several threads.
// An exception from `produce` or `work` (e.g. std::bad_alloc on a huge input) is such an error
// (Internal, with its message), and a thread that cannot be started is ResourceExhausted: nothing
// escapes, and every started thread is joined before the function returns.
#ifndef TRAJBENCH_SERVER_EVAL_PRODUCER_WORKERS_H_
#define TRAJBENCH_SERVER_EVAL_PRODUCER_WORKERS_H_

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::eval {

// `call()` as a status, an escaping exception becoming an Internal error.
template <typename Call>
absl::Status StatusOfCall(const Call& call) {
  try {
    return call();
  } catch (const std::exception& exception) {
    return absl::InternalError(absl::StrCat("unexpected exception: ", exception.what()));
  } catch (...) {
    return absl::InternalError("unexpected exception");
  }
}

template <typename Item>
absl::Status RunProducerWorkers(
    int threads, size_t capacity,
    const std::function<absl::Status(const std::function<bool(Item)>& push)>& produce,
    const std::function<absl::Status(Item&)>& work) {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Item> queue;
  bool producing = true;
  absl::Status first_error;
  capacity = std::max<size_t>(capacity, 1);

  const auto fail = [&](const absl::Status& status) {
    std::lock_guard<std::mutex> lock(mutex);
    if (first_error.ok()) first_error = status;
    queue.clear();
    changed.notify_all();
  };
  const std::function<bool(Item)> push = [&](Item item) {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [&] { return !first_error.ok() || queue.size() < capacity; });
    if (!first_error.ok()) return false;
    queue.push_back(std::move(item));
    changed.notify_all();
    return true;
  };
  const auto worker = [&] {
    while (true) {
      Item item;
      {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [&] { return !first_error.ok() || !queue.empty() || !producing; });
        if (!first_error.ok() || queue.empty()) return;
        item = std::move(queue.front());
        queue.pop_front();
        changed.notify_all();
      }
      if (absl::Status status = StatusOfCall([&] { return work(item); }); !status.ok()) {
        fail(status);
        return;
      }
    }
  };

  std::vector<std::thread> workers;
  workers.reserve(static_cast<size_t>(std::max(threads, 1)));
  for (int i = 0; i < std::max(threads, 1); ++i) {
    try {
      workers.emplace_back(worker);
    } catch (const std::exception& exception) {
      fail(absl::ResourceExhaustedError(
          absl::StrCat("cannot start worker thread ", i + 1, ": ", exception.what())));
      break;
    }
  }
  if (!workers.empty() && first_error.ok()) {
    const absl::Status produced = StatusOfCall([&] { return produce(push); });
    if (!produced.ok()) fail(produced);
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    producing = false;
    changed.notify_all();
  }
  for (std::thread& thread : workers) thread.join();
  return first_error;
}

}  // namespace trajbench::eval

#endif  // TRAJBENCH_SERVER_EVAL_PRODUCER_WORKERS_H_
