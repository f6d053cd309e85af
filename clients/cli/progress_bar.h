// A one-line progress bar on stderr for long commands (synth, import). It draws only when stderr
// is a terminal, so that logs and pipes stay clean; Update() is cheap and thread-safe and redraws
// at most ten times a second. The counts never go backwards: Update keeps the largest done and
// failed counts it was given, so reports that arrive out of order from worker threads are harmless.
#ifndef TRAJBENCH_CLIENTS_CLI_PROGRESS_BAR_H_
#define TRAJBENCH_CLIENTS_CLI_PROGRESS_BAR_H_

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace trajbench::cli {

class ProgressBar {
 public:
  // `label` precedes the bar ("import"); `total` may be 0 when unknown (then only counts show).
  ProgressBar(std::string label, int64_t total);
  ~ProgressBar();

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void SetTotal(int64_t total);
  // Records that `done` items are finished (a smaller count than one seen before is ignored).
  void Update(int64_t done);
  // Records that `done` items are finished, `failed` of them failed (shown when > 0).
  void Update(int64_t done, int64_t failed);
  // The largest counts recorded so far.
  int64_t done();
  int64_t failed();
  // Writes `line` (and a newline) to stderr above the bar, whether or not the bar is drawn.
  void Print(const std::string& line);
  // Draws the final state and ends the line (also done by the destructor).
  void Finish();

 private:
  // Update's body; mutex_ is held.
  void UpdateLocked(int64_t done);
  void Draw(bool final);

  std::string label_;
  int64_t total_;
  int64_t done_ = 0;
  int64_t failed_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  std::mutex mutex_;
};

// Formats a bar line: "label [#####.....]  50/100  12.3/s  ETA 4s", followed by "  3 failed" when
// `failed` > 0. Exposed for tests.
std::string FormatProgressLine(const std::string& label, int64_t done, int64_t total,
                               double seconds, int width, int64_t failed = 0);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_PROGRESS_BAR_H_
