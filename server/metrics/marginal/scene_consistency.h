// Scene-consistency counts of a joint prediction: how many (mode, agent) pairs collide with
// another predicted agent, or leave the road. Both are pooled counts so that a caller reports a
// rate as SetRatio(hits, pairs).
//
// Collision (the A2 multi-world rule): agent a collides in mode m when, at some future step, its
// centre is strictly closer than `collision_distance` to the centre of any other agent of the
// prediction (evaluated or not) at the same step.
// Off road: offroad.h counts the pairs whose box crosses a road edge, with the same PairCount.
#ifndef TRAJBENCH_SERVER_METRICS_MARGINAL_SCENE_CONSISTENCY_H_
#define TRAJBENCH_SERVER_METRICS_MARGINAL_SCENE_CONSISTENCY_H_

#include <span>

#include "server/metrics/core/prediction.h"

namespace trajbench::metrics {

struct PairCount {
  int hits = 0;   // (mode, agent) pairs with the event
  int pairs = 0;  // (mode, agent) pairs examined
};

// Over `modes` (mode indices) x `agent_slots` (indices into prediction.agents); the prediction is
// assumed validated and the indices in range.
PairCount CountCollisions(const Prediction& prediction, std::span<const int> modes,
                          std::span<const int> agent_slots, double collision_distance);

}  // namespace trajbench::metrics

#endif  // TRAJBENCH_SERVER_METRICS_MARGINAL_SCENE_CONSISTENCY_H_
