#include "datasets/scene/traffic_signal.h"

#include <gtest/gtest.h>

namespace trajbench::scene {
namespace {

// Numbering from WO TrafficSignalLaneState.State (reference/waymo.md section 2).
TEST(TrafficSignalTest, NumberingMatchesWaymo) {
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kUnknown), 0);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kArrowStop), 1);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kArrowCaution), 2);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kArrowGo), 3);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kStop), 4);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kCaution), 5);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kGo), 6);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kFlashingStop), 7);
  EXPECT_EQ(static_cast<int32_t>(TrafficSignalState::kFlashingCaution), 8);
}

TEST(TrafficSignalTest, NamesAndParse) {
  EXPECT_EQ(TrafficSignalStateName(TrafficSignalState::kArrowStop), "arrow_stop");
  EXPECT_EQ(TrafficSignalStateName(TrafficSignalState::kFlashingCaution), "flashing_caution");
  EXPECT_EQ(TrafficSignalStateName(TrafficSignalState::kGo), "go");
  for (int32_t i = 0; i <= 8; ++i) {
    const auto state = static_cast<TrafficSignalState>(i);
    EXPECT_EQ(ParseTrafficSignalState(TrafficSignalStateName(state)), state) << i;
  }
  EXPECT_EQ(ParseTrafficSignalState("STOP"), std::nullopt);
  EXPECT_EQ(ParseTrafficSignalState("invalid"), std::nullopt);
}

TEST(TrafficSignalTest, ValuesOutsideTheListAreNamedInvalid) {
  EXPECT_EQ(TrafficSignalStateName(static_cast<TrafficSignalState>(9)), "invalid");
  EXPECT_EQ(TrafficSignalStateName(static_cast<TrafficSignalState>(-1)), "invalid");
}

// waymo.md section 4: stop = ARROW_STOP or STOP, not FLASHING_STOP.
TEST(TrafficSignalTest, StopStatesAreArrowStopAndStopOnly) {
  for (int32_t i = 0; i <= 8; ++i) {
    const auto state = static_cast<TrafficSignalState>(i);
    EXPECT_EQ(IsStopState(state), i == 1 || i == 4) << i;
  }
}

}  // namespace
}  // namespace trajbench::scene
