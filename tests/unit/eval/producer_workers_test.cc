#include "server/eval/producer_workers.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <stdexcept>

namespace trajbench::eval {
namespace {

// Pushes 0, 1, ..., count - 1 and counts the accepted pushes.
std::function<absl::Status(const std::function<bool(int)>&)> Numbers(int count,
                                                                     std::atomic<int>* pushed) {
  return [count, pushed](const std::function<bool(int)>& push) {
    for (int i = 0; i < count; ++i) {
      if (!push(i)) return absl::OkStatus();
      ++*pushed;
    }
    return absl::OkStatus();
  };
}

TEST(ProducerWorkersTest, EveryItemIsWorkedOnce) {
  // 1000 items 0..999 through a queue of 2 to 3 workers: their sum is 999 * 1000 / 2 = 499500.
  std::atomic<int64_t> sum{0};
  std::atomic<int> pushed{0};
  const absl::Status status =
      RunProducerWorkers<int>(3, 2, Numbers(1000, &pushed), [&sum](int& item) {
        sum += item;
        return absl::OkStatus();
      });
  EXPECT_TRUE(status.ok()) << status;
  EXPECT_EQ(sum.load(), 499500);
  EXPECT_EQ(pushed.load(), 1000);
}

TEST(ProducerWorkersTest, MoreWorkersThanItems) {
  std::atomic<int> worked{0};
  std::atomic<int> pushed{0};
  const absl::Status status = RunProducerWorkers<int>(8, 4, Numbers(3, &pushed), [&](int&) {
    ++worked;
    return absl::OkStatus();
  });
  EXPECT_TRUE(status.ok()) << status;
  EXPECT_EQ(worked.load(), 3);
}

TEST(ProducerWorkersTest, FirstWorkerErrorStopsTheProducer) {
  // Every item from 5 on fails. Each of the two workers fails on the first such item it pops, so
  // at most items 5 and 6 are popped and one more waits in the queue (capacity 1) before every
  // later push is refused: at most 8 pushes succeed, whatever the scheduling.
  std::atomic<int> pushed{0};
  const absl::Status status = RunProducerWorkers<int>(
      2, 1, Numbers(100000, &pushed),
      [](int& item) { return item >= 5 ? absl::DataLossError("bad item") : absl::OkStatus(); });
  EXPECT_EQ(status, absl::DataLossError("bad item"));
  EXPECT_LE(pushed.load(), 8);
  EXPECT_GE(pushed.load(), 6);
}

TEST(ProducerWorkersTest, ExceptionsBecomeErrors) {
  std::atomic<int> pushed{0};
  absl::Status status = RunProducerWorkers<int>(2, 1, Numbers(10, &pushed), [](int& item) {
    if (item == 3) throw std::runtime_error("worker blew up");
    return absl::OkStatus();
  });
  EXPECT_EQ(status.code(), absl::StatusCode::kInternal);
  EXPECT_NE(status.message().find("worker blew up"), std::string::npos) << status;

  status = RunProducerWorkers<int>(
      2, 1,
      [](const std::function<bool(int)>& push) -> absl::Status {
        push(1);
        throw std::runtime_error("producer blew up");
      },
      [](int&) { return absl::OkStatus(); });
  EXPECT_EQ(status.code(), absl::StatusCode::kInternal);
  EXPECT_NE(status.message().find("producer blew up"), std::string::npos) << status;
}

TEST(ProducerWorkersTest, ProducerErrorIsReturned) {
  const absl::Status status = RunProducerWorkers<int>(
      2, 1, [](const std::function<bool(int)>&) { return absl::NotFoundError("no input"); },
      [](int&) { return absl::OkStatus(); });
  EXPECT_EQ(status, absl::NotFoundError("no input"));
}

}  // namespace
}  // namespace trajbench::eval
