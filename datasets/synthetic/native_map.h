// NativeMap: a synthetic road network as one dataset stores it (scene::RawMap, in the map frame),
// with the ids of the lane features each network lane was stored as, and the id source the
// builders draw from.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_NATIVE_MAP_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_NATIVE_MAP_H_

#include <cstdint>
#include <vector>

#include "datasets/scene/raw_scene.h"
#include "datasets/synthetic/random.h"

namespace trajbench::synthetic {

struct NativeMap {
  scene::RawMap map;
  // Per network lane, the ids of its stored pieces in travel order.
  std::vector<std::vector<int64_t>> lane_piece_ids;
};

// Increasing, unique feature ids: a random start, then random steps of 1..max_step.
class IdSource {
 public:
  IdSource(int64_t start, int max_step, Rng& rng) : next_(start), max_step_(max_step), rng_(rng) {}
  int64_t Next() {
    const int64_t id = next_;
    next_ += rng_.UniformInt(1, max_step_);
    return id;
  }

 private:
  int64_t next_;
  int max_step_;
  Rng& rng_;
};

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_NATIVE_MAP_H_
