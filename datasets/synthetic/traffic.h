// The traffic of one synthetic scene, noise-free, in the road network's local frame: vehicles,
// buses and motorcycles follow lane routes (inbound lane, connector, outbound lane) with the
// intelligent driver model (IDM) behind the nearest agent ahead in their corridor, slow down for
// curves, stop at the stop line when their arm's light is not green and turn at junctions;
// cyclists ride the bike lanes (or the outer lane) the same way; pedestrians walk the sidewalks,
// wait at the curb and cross on the crosswalks while their arm is red; parked cars and static
// objects stand beside the road. One vehicle is the ego. Every agent exists for the whole scene;
// whether it is observed is decided by the sensing model.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_TRAFFIC_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_TRAFFIC_H_

#include <Eigen/Core>
#include <vector>

#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/random.h"
#include "datasets/synthetic/road_network.h"
#include "datasets/synthetic/signal_plan.h"

namespace trajbench::synthetic {

enum class AgentKind { kCar, kBus, kMotorcycle, kCyclist, kPedestrian, kParkedCar, kStaticObject };

struct TruthSample {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // box centre
  double heading = 0.0;
  double speed = 0.0;  // along the heading
};

struct SimulatedAgent {
  AgentKind kind = AgentKind::kCar;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
  std::vector<TruthSample> samples;  // one per scene step
};

struct Traffic {
  std::vector<SimulatedAgent> agents;
  int ego = 0;  // index into agents
  SignalPlan signals;
};

// Simulates config.num_steps steps of config.dt after a warm-up, starting at scene time 0.
Traffic SimulateTraffic(const RoadNetwork& network, const DomainConfig& config, Rng& rng);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_TRAFFIC_H_
