// The road network of one synthetic scene, in a local frame with the junction centre at the
// origin: 2 to 4 arms leave the centre (straight or with constant curvature), each with 1-3 lanes
// per direction (right-hand traffic), an optional bike lane per direction, a shoulder / parking
// strip and sidewalks. With 3 or 4 arms the arms meet in a junction joined by connector lanes
// (straight, left and right turns as cubic Bezier curves) and crossed by one crosswalk per arm;
// with 2 arms the road is a bend without a junction.
//
// Arm geometry: the reference line of arm k starts at distance junction_radius from the origin in
// direction angle, heading outwards; arc length s along it runs from 0 (the stop line of the
// inbound lanes) to the arm length, and the straight extension to negative s reaches into the
// junction (the crosswalk lies at s in [-kCrosswalkOuter, -kCrosswalkInner]). Lateral offsets
// are positive to the left of the outward direction: inbound lanes on the left, outbound lanes on
// the right.
#ifndef TRAJBENCH_DATASETS_SYNTHETIC_ROAD_NETWORK_H_
#define TRAJBENCH_DATASETS_SYNTHETIC_ROAD_NETWORK_H_

#include <array>
#include <vector>

#include "datasets/synthetic/domain.h"
#include "datasets/synthetic/path.h"
#include "datasets/synthetic/random.h"

namespace trajbench::synthetic {

inline constexpr double kCrosswalkInner = 2.0;  // [m] before the stop line, along the arm
inline constexpr double kCrosswalkOuter = 6.0;  // [m]
inline constexpr double kBikeLaneWidth = 1.8;   // [m]
inline constexpr double kShoulderWidth = 2.4;   // [m], parking strip outside the outer lane
inline constexpr double kSidewalkOffset = 1.8;  // [m] beyond the road edge

enum class LaneKind { kVehicle, kBike };
enum class Turn { kNone, kStraight, kLeft, kRight };

struct NetworkLane {
  LaneKind kind = LaneKind::kVehicle;
  Path path;  // centerline in the direction of travel, dense (0.25 m)
  double width = 0.0;
  double speed_limit = 0.0;  // [m/s]
  bool connector = false;    // joins two arms (inside the junction for 3-4 arms)
  int arm = -1;              // arm lanes: their arm; connectors: the arm they come from
  int to_arm = -1;           // connectors: the arm they lead to
  bool inbound = false;      // arm lanes: travelling towards the centre
  int lane_number = 0;       // arm lanes: 0 = next to the centre line; bike lanes: -1
  double offset = 0.0;       // arm lanes: lateral offset of the centerline from the reference
  Turn turn = Turn::kNone;   // connectors
  std::vector<int> predecessors;
  std::vector<int> successors;
};

struct Arm {
  double angle = 0.0;
  double curvature = 0.0;
  Path reference;  // dense, from s = 0 to length
  double length = 0.0;
  int lanes_per_direction = 1;
  double lane_width = 3.5;
  bool bike_lane = false;
  double speed_limit = 0.0;
  std::vector<int> inbound_lanes;   // vehicle lanes, innermost first
  std::vector<int> outbound_lanes;  // vehicle lanes, innermost first
  int inbound_bike = -1;
  int outbound_bike = -1;

  // Offset of the outer edge of the carriageway (lanes and bike lane) [m].
  double CarriagewayHalfWidth() const;
  // Offset of the road edge (carriageway plus shoulder) [m].
  double RoadHalfWidth() const { return CarriagewayHalfWidth() + kShoulderWidth; }
};

struct Crosswalk {
  int arm = 0;
  // [e1[0], e1[1], e2[1], e2[0]]: edge 1 at s = -kCrosswalkOuter, edge 2 at -kCrosswalkInner,
  // each from the right road edge to the left one.
  std::array<Eigen::Vector2d, 4> polygon;
};

struct RoadNetwork {
  std::vector<Arm> arms;
  std::vector<NetworkLane> lanes;
  std::vector<Crosswalk> crosswalks;
  double junction_radius = 0.0;
  bool junction = false;    // 3 or 4 arms
  bool signalized = false;  // junction with traffic signals (else stop signs)

  // Point at arc length s and lateral offset d of arm `arm` (s < 0 extends straight inwards).
  Eigen::Vector2d ArmPoint(int arm, double s, double d) const;
};

RoadNetwork GenerateRoadNetwork(const DomainConfig& config, Rng& rng);

}  // namespace trajbench::synthetic

#endif  // TRAJBENCH_DATASETS_SYNTHETIC_ROAD_NETWORK_H_
