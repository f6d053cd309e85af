#include "datasets/synthetic/road_network.h"

#include <gtest/gtest.h>

#include "absl/strings/str_cat.h"

namespace trajbench::synthetic {
namespace {

TEST(RoadNetworkTest, LanesConnectEndToEndAndEveryInboundLaneContinues) {
  for (Domain domain : {Domain::kA2, Domain::kWo}) {
    const DomainConfig& config = GetDomainConfig(domain);
    for (uint64_t seed = 0; seed < 40; ++seed) {
      Rng rng(seed);
      const RoadNetwork net = GenerateRoadNetwork(config, rng);
      SCOPED_TRACE(absl::StrCat(DomainName(domain), " seed ", seed));
      ASSERT_GE(net.arms.size(), 2u);
      ASSERT_LE(net.arms.size(), 4u);
      EXPECT_EQ(net.junction, net.arms.size() >= 3);
      EXPECT_EQ(net.crosswalks.size(), net.junction ? net.arms.size() : 0u);
      for (const Arm& arm : net.arms) {
        EXPECT_GE(arm.lanes_per_direction, config.min_lanes_per_direction);
        EXPECT_LE(arm.lanes_per_direction, config.max_lanes_per_direction);
        EXPECT_EQ(arm.inbound_lanes.size(), static_cast<size_t>(arm.lanes_per_direction));
        for (int lane : arm.inbound_lanes) EXPECT_FALSE(net.lanes[lane].successors.empty());
      }
      for (const NetworkLane& lane : net.lanes) {
        for (int next : lane.successors) {
          // Consecutive lanes share the joint point (within the 0.25 m sampling).
          const Eigen::Vector2d end = lane.path.points().back();
          const Eigen::Vector2d start = net.lanes[next].path.points().front();
          EXPECT_LT((end - start).norm(), 1e-6);
          EXPECT_EQ(net.lanes[next].kind, lane.kind);
        }
        if (lane.connector) {
          EXPECT_EQ(lane.predecessors.size(), 1u);
          EXPECT_EQ(lane.successors.size(), 1u);
        }
      }
    }
  }
}

TEST(RoadNetworkTest, ArmLanesAreOffsetByWholeLaneWidths) {
  Rng rng(3);
  const RoadNetwork net = GenerateRoadNetwork(GetDomainConfig(Domain::kWo), rng);
  const Arm& arm = net.arms[0];
  // Outbound lane n lies (n + 0.5) lane widths to the right of the reference line at its start.
  for (int n = 0; n < arm.lanes_per_direction; ++n) {
    const Eigen::Vector2d start = net.lanes[arm.outbound_lanes[n]].path.points().front();
    EXPECT_NEAR((start - net.ArmPoint(0, 0.0, -(n + 0.5) * arm.lane_width)).norm(), 0.0, 1e-9);
  }
}

}  // namespace
}  // namespace trajbench::synthetic
