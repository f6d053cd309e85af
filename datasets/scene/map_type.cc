#include "datasets/scene/map_type.h"

#include <array>

namespace trajbench::scene {
namespace {

constexpr std::array<std::string_view, kNumMapElementTypes> kNames = {
    "vehicle_lane", "bike_lane", "bus_lane",  "crosswalk",
    "road_edge",    "road_line", "stop_sign", "drivable_area_boundary",
    "speed_bump",   "driveway",  "unknown",
};

}  // namespace

std::string_view MapElementTypeName(MapElementType type) { return kNames[static_cast<int>(type)]; }

std::optional<MapElementType> ParseMapElementType(std::string_view name) {
  for (int i = 0; i < kNumMapElementTypes; ++i) {
    if (kNames[i] == name) return static_cast<MapElementType>(i);
  }
  return std::nullopt;
}

bool IsLane(MapElementType type) {
  return type == MapElementType::kVehicleLane || type == MapElementType::kBikeLane ||
         type == MapElementType::kBusLane;
}

}  // namespace trajbench::scene
