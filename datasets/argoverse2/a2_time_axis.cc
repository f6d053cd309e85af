#include "datasets/argoverse2/a2_time_axis.h"

namespace trajbench::argoverse2 {

std::vector<double> A2TimestampsSeconds(double start_ns, double end_ns, int64_t num_timestamps) {
  std::vector<double> seconds;
  if (num_timestamps <= 0) return seconds;
  seconds.reserve(num_timestamps);
  const double step = num_timestamps > 1 ? (end_ns - start_ns) / (num_timestamps - 1) : 0.0;
  for (int64_t i = 0; i < num_timestamps; ++i) {
    const double ns = i + 1 == num_timestamps && num_timestamps > 1
                          ? end_ns
                          : static_cast<double>(i) * step + start_ns;
    seconds.push_back(ns / 1e9);
  }
  return seconds;
}

}  // namespace trajbench::argoverse2
