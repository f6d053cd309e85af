#include "datasets/scene/map_type.h"

#include <gtest/gtest.h>

namespace trajbench::scene {
namespace {

TEST(MapTypeTest, NamesAreTheDocumentedLowerCaseWords) {
  EXPECT_EQ(MapElementTypeName(MapElementType::kVehicleLane), "vehicle_lane");
  EXPECT_EQ(MapElementTypeName(MapElementType::kBikeLane), "bike_lane");
  EXPECT_EQ(MapElementTypeName(MapElementType::kBusLane), "bus_lane");
  EXPECT_EQ(MapElementTypeName(MapElementType::kCrosswalk), "crosswalk");
  EXPECT_EQ(MapElementTypeName(MapElementType::kRoadEdge), "road_edge");
  EXPECT_EQ(MapElementTypeName(MapElementType::kRoadLine), "road_line");
  EXPECT_EQ(MapElementTypeName(MapElementType::kStopSign), "stop_sign");
  EXPECT_EQ(MapElementTypeName(MapElementType::kDrivableAreaBoundary), "drivable_area_boundary");
  EXPECT_EQ(MapElementTypeName(MapElementType::kSpeedBump), "speed_bump");
  EXPECT_EQ(MapElementTypeName(MapElementType::kDriveway), "driveway");
  EXPECT_EQ(MapElementTypeName(MapElementType::kUnknown), "unknown");
}

TEST(MapTypeTest, ParseInvertsNameForEveryType) {
  for (int i = 0; i < kNumMapElementTypes; ++i) {
    const auto type = static_cast<MapElementType>(i);
    EXPECT_EQ(ParseMapElementType(MapElementTypeName(type)), type) << i;
  }
}

TEST(MapTypeTest, ParseRejectsOtherStrings) {
  EXPECT_EQ(ParseMapElementType("lane"), std::nullopt);
  EXPECT_EQ(ParseMapElementType("Crosswalk"), std::nullopt);
  EXPECT_EQ(ParseMapElementType(""), std::nullopt);
}

TEST(MapTypeTest, IsLaneOnlyForTheThreeLaneTypes) {
  EXPECT_TRUE(IsLane(MapElementType::kVehicleLane));
  EXPECT_TRUE(IsLane(MapElementType::kBikeLane));
  EXPECT_TRUE(IsLane(MapElementType::kBusLane));
  EXPECT_FALSE(IsLane(MapElementType::kCrosswalk));
  EXPECT_FALSE(IsLane(MapElementType::kRoadEdge));
  EXPECT_FALSE(IsLane(MapElementType::kRoadLine));
  EXPECT_FALSE(IsLane(MapElementType::kDrivableAreaBoundary));
  EXPECT_FALSE(IsLane(MapElementType::kUnknown));
}

}  // namespace
}  // namespace trajbench::scene
