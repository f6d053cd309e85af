#include "datasets/homogenize/protocol_map.h"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "datasets/homogenize/crosswalk_centre_line.h"
#include "datasets/homogenize/map_pieces.h"

namespace trajbench::homogenize {
namespace {

// The native lane type as the dataset names it.
std::string NativeLaneType(const scene::RawLane& lane, scene::DatasetId dataset) {
  if (dataset == scene::DatasetId::kWaymo) {
    switch (lane.wo_type) {
      case scene::WoLaneType::kUndefined:
        return "TYPE_UNDEFINED";
      case scene::WoLaneType::kFreeway:
        return "TYPE_FREEWAY";
      case scene::WoLaneType::kSurfaceStreet:
        return "TYPE_SURFACE_STREET";
      case scene::WoLaneType::kBikeLane:
        return "TYPE_BIKE_LANE";
    }
    return absl::StrCat(static_cast<int32_t>(lane.wo_type));
  }
  switch (lane.type) {
    case scene::MapElementType::kVehicleLane:
      return "VEHICLE";
    case scene::MapElementType::kBikeLane:
      return "BIKE";
    case scene::MapElementType::kBusLane:
      return "BUS";
    default:
      return std::string(scene::MapElementTypeName(lane.type));
  }
}

bool HasBoundaries(const scene::RawLane& lane) {
  return !lane.left_boundary.empty() || !lane.right_boundary.empty() ||
         !lane.left_boundaries.empty() || !lane.right_boundaries.empty();
}

void AddElement(int64_t id, scene::MapElementType type, scene::Polyline polyline,
                const ProtocolMapOptions& options, DecisionCounts* decisions,
                std::vector<scene::MapElement>* map) {
  scene::MapElement& element = map->emplace_back();
  element.id = id;
  element.type = type;
  element.polyline = std::move(polyline);
  if (!options.fit_pieces) return;
  absl::StatusOr<std::vector<scene::BernsteinPiece>> pieces = FitMapPieces(element.polyline);
  if (pieces.ok()) {
    element.pieces = *std::move(pieces);
  } else {
    CountDecision(decisions, "map.pieces_not_fitted");
  }
}

void ConvertLanes(const std::vector<scene::RawLane>& lanes, scene::DatasetId dataset,
                  const ProtocolMapOptions& options, DecisionCounts* decisions,
                  std::vector<scene::MapElement>* map) {
  for (const scene::RawLane& lane : lanes) {
    if (!scene::IsLane(lane.type)) {
      CountDecision(decisions, "map.lane.unknown_type_removed");
      continue;
    }
    if (lane.centerline.empty()) {
      CountDecision(decisions, "map.lane.empty_removed");
      continue;
    }
    CountDecision(decisions, absl::StrCat("map.lane_type.", NativeLaneType(lane, dataset), "->",
                                          std::string(scene::MapElementTypeName(lane.type))));
    if (HasBoundaries(lane)) CountDecision(decisions, "map.lane.boundaries_removed");
    if (lane.is_intersection) CountDecision(decisions, "map.lane.intersection_label_removed");
    if (lane.centerline_source == scene::CenterlineSource::kDerivedFromBoundaries) {
      CountDecision(decisions, "map.lane.centerline_derived_from_boundaries");
    }
    AddElement(lane.id, lane.type, scene::PolylineFromXyz(lane.centerline), options, decisions,
               map);
  }
}

void ConvertCrosswalks(const std::vector<scene::RawPolygon>& crosswalks, scene::DatasetId dataset,
                       const ProtocolMapOptions& options, DecisionCounts* decisions,
                       std::vector<scene::MapElement>* map) {
  for (const scene::RawPolygon& crosswalk : crosswalks) {
    std::optional<scene::Polyline> centre = CrosswalkCentreLine(crosswalk, dataset);
    if (!centre.has_value()) {
      CountDecision(decisions, "map.crosswalk.degenerate_removed");
      continue;
    }
    CountDecision(decisions, "map.crosswalk.centre_line");
    std::vector<Eigen::Vector2d> reversed(centre->points().rbegin(), centre->points().rend());
    AddElement(crosswalk.id, scene::MapElementType::kCrosswalk, *std::move(centre), options,
               decisions, map);
    if (options.crosswalks_both_directions) {
      CountDecision(decisions, "map.crosswalk.reversed_copy_added");
      AddElement(crosswalk.id, scene::MapElementType::kCrosswalk,
                 scene::Polyline(std::move(reversed)), options, decisions, map);
    }
  }
}

}  // namespace

std::vector<scene::MapElement> ConvertProtocolMap(const scene::RawMap& map,
                                                  scene::DatasetId dataset,
                                                  const ProtocolMapOptions& options,
                                                  DecisionCounts* decisions) {
  std::vector<scene::MapElement> elements;
  elements.reserve(map.lanes.size() + 2 * map.crosswalks.size());
  ConvertLanes(map.lanes, dataset, options, decisions, &elements);
  ConvertCrosswalks(map.crosswalks, dataset, options, decisions, &elements);
  CountDecision(decisions, "map.road_line.removed", static_cast<int64_t>(map.road_lines.size()));
  CountDecision(decisions, "map.stop_sign.removed", static_cast<int64_t>(map.stop_signs.size()));
  CountDecision(decisions, "map.speed_bump.removed", static_cast<int64_t>(map.speed_bumps.size()));
  CountDecision(decisions, "map.driveway.removed", static_cast<int64_t>(map.driveways.size()));
  return elements;
}

}  // namespace trajbench::homogenize
