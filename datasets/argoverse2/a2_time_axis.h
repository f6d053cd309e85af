// The A2 time axis: timestamps in seconds of the num_timestamps steps of a scenario, from the
// scenario's start_timestamp and end_timestamp (nanoseconds, stored as doubles), as av2 computes
// it: numpy.linspace(start, end, num) / 1e9, i.e. (start + i * (end - start) / (num - 1)) / 1e9
// with the last value exactly end / 1e9 (one step: start / 1e9; none: empty).
#ifndef TRAJBENCH_DATASETS_ARGOVERSE2_A2_TIME_AXIS_H_
#define TRAJBENCH_DATASETS_ARGOVERSE2_A2_TIME_AXIS_H_

#include <cstdint>
#include <vector>

namespace trajbench::argoverse2 {

std::vector<double> A2TimestampsSeconds(double start_ns, double end_ns, int64_t num_timestamps);

}  // namespace trajbench::argoverse2

#endif  // TRAJBENCH_DATASETS_ARGOVERSE2_A2_TIME_AXIS_H_
