#include "clients/cli/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace trajbench::cli {

namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
}  // namespace

std::string FormatProgressLine(const std::string& label, int64_t done, int64_t total,
                               double seconds, int width, int64_t failed) {
  const double rate = seconds > 0.0 ? static_cast<double>(done) / seconds : 0.0;
  std::string line = label;
  if (total > 0) {
    const double fraction = std::clamp(static_cast<double>(done) / total, 0.0, 1.0);
    const int filled = static_cast<int>(std::floor(fraction * width));
    absl::StrAppend(&line, " [", std::string(filled, '#'), std::string(width - filled, '.'), "] ",
                    done, "/", total);
  } else {
    absl::StrAppend(&line, " ", done);
  }
  absl::StrAppend(&line, absl::StrFormat("  %.1f/s", rate));
  if (total > 0 && rate > 0.0 && done < total) {
    absl::StrAppend(&line, absl::StrFormat("  ETA %.0fs", (total - done) / rate));
  }
  if (failed > 0) absl::StrAppend(&line, "  ", failed, " failed");
  return line;
}

ProgressBar::ProgressBar(std::string label, int64_t total)
    : label_(std::move(label)),
      total_(total),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

ProgressBar::~ProgressBar() { Finish(); }

void ProgressBar::SetTotal(int64_t total) {
  std::lock_guard<std::mutex> lock(mutex_);
  total_ = total;
}

void ProgressBar::Update(int64_t done) {
  std::lock_guard<std::mutex> lock(mutex_);
  UpdateLocked(done);
}

void ProgressBar::Update(int64_t done, int64_t failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  failed_ = std::max(failed_, failed);
  UpdateLocked(done);
}

void ProgressBar::UpdateLocked(int64_t done) {
  done_ = std::max(done_, done);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < kRedrawInterval) return;
  last_draw_ = now;
  Draw(false);
}

int64_t ProgressBar::done() {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

int64_t ProgressBar::failed() {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

void ProgressBar::Print(const std::string& line) {
  std::lock_guard<std::mutex> lock(mutex_);
  std::fprintf(stderr, "%s%s\n", enabled_ && !finished_ ? "\r\033[K" : "", line.c_str());
  if (!finished_) Draw(false);
}

void ProgressBar::Finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  Draw(true);
}

void ProgressBar::Draw(bool final) {
  if (!enabled_) return;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s\033[K%s",
               FormatProgressLine(label_, done_, total_, seconds, kBarWidth, failed_).c_str(),
               final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace trajbench::cli
