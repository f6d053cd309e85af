// The homogenized map-element taxonomy shared by A2 and WO. Every native map feature maps onto
// exactly one of these: A2 lane_type VEHICLE / BIKE / BUS -> kVehicleLane / kBikeLane / kBusLane,
// A2 pedestrian crossings -> kCrosswalk, A2 drivable-area outlines -> kDrivableAreaBoundary;
// WO lanes of type FREEWAY or SURFACE_STREET -> kVehicleLane, BIKE_LANE -> kBikeLane,
// UNDEFINED -> kUnknown, and each other WO MapFeature kind to the member of the same name.
#ifndef TRAJBENCH_DATASETS_SCENE_MAP_TYPE_H_
#define TRAJBENCH_DATASETS_SCENE_MAP_TYPE_H_

#include <optional>
#include <string_view>

namespace trajbench::scene {

enum class MapElementType {
  kVehicleLane,
  kBikeLane,
  kBusLane,
  kCrosswalk,
  kRoadEdge,
  kRoadLine,
  kStopSign,
  kDrivableAreaBoundary,
  kSpeedBump,
  kDriveway,
  kUnknown,
};

inline constexpr int kNumMapElementTypes = 11;

// Lower-case stable name ("vehicle_lane", "crosswalk", "drivable_area_boundary", ...), used in
// files, JSON and the wire format.
std::string_view MapElementTypeName(MapElementType type);

// Inverse of MapElementTypeName; nullopt for any other string.
std::optional<MapElementType> ParseMapElementType(std::string_view name);

// True for kVehicleLane, kBikeLane and kBusLane.
bool IsLane(MapElementType type);

}  // namespace trajbench::scene

#endif  // TRAJBENCH_DATASETS_SCENE_MAP_TYPE_H_
