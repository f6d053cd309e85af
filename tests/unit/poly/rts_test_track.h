// A test-owned track and its RtsObservations view, shared by the RTS smoother and outlier tests.
#ifndef TRAJBENCH_TESTS_UNIT_POLY_RTS_TEST_TRACK_H_
#define TRAJBENCH_TESTS_UNIT_POLY_RTS_TEST_TRACK_H_

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "datasets/poly/rts_smoother.h"

namespace trajbench::poly {

// A track owned by the test; view() gives the RtsObservations over it.
struct Track {
  std::vector<double> timestamps;
  std::vector<Eigen::Vector2d> positions;
  std::vector<Eigen::Vector2d> velocities;
  std::unique_ptr<bool[]> valid;  // std::vector<bool> is not contiguous
  std::size_t valid_size = 0;

  void MarkInvalid(std::size_t step) {
    if (valid == nullptr) {
      valid_size = timestamps.size();
      valid = std::make_unique<bool[]>(valid_size);
      for (std::size_t i = 0; i < valid_size; ++i) valid[i] = true;
    }
    valid[step] = false;
  }
  RtsObservations view() const {
    return {timestamps, positions, velocities, std::span<const bool>(valid.get(), valid_size)};
  }
  bool IsValid(std::size_t step) const { return valid == nullptr || valid[step]; }
};

}  // namespace trajbench::poly

#endif  // TRAJBENCH_TESTS_UNIT_POLY_RTS_TEST_TRACK_H_
