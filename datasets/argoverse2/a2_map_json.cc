#include "datasets/argoverse2/a2_map_json.h"

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_centerline.h"
#include "datasets/argoverse2/file_bytes.h"
#include "datasets/scene/status_macros.h"
#include "nlohmann/json.hpp"

namespace trajbench::argoverse2 {
namespace {

using Json = nlohmann::ordered_json;
using scene::MapElementType;
using scene::MapPoints;

// Where a value sits: the source name and the JSON path inside it.
struct Where {
  const std::string& source;
  std::string path;

  Where Field(const char* key) const { return {source, absl::StrCat(path, ".", key)}; }
  Where Index(size_t index) const { return {source, absl::StrCat(path, "[", index, "]")}; }
  absl::Status Error(const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrCat(source, ": ", path, ": ", what));
  }
};

absl::StatusOr<const Json*> Member(const Json& object, const char* key, const Where& where) {
  const auto it = object.find(key);
  if (it == object.end()) return where.Field(key).Error("missing");
  return &*it;
}

absl::StatusOr<double> Number(const Json& value, const Where& where) {
  if (!value.is_number()) return where.Error("expected a number");
  return value.get<double>();
}

absl::StatusOr<int64_t> Integer(const Json& value, const Where& where) {
  if (value.is_number_unsigned()) {
    const uint64_t unsigned_value = value.get<uint64_t>();
    if (unsigned_value > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      return where.Error(absl::StrCat("integer ", unsigned_value, " does not fit in int64"));
    }
    return static_cast<int64_t>(unsigned_value);
  }
  if (!value.is_number_integer()) return where.Error("expected an integer");
  return value.get<int64_t>();
}

absl::StatusOr<std::optional<int64_t>> OptionalInteger(const Json& value, const Where& where) {
  if (value.is_null()) return std::nullopt;
  TRAJBENCH_ASSIGN_OR_RETURN(int64_t integer, Integer(value, where));
  return integer;
}

absl::StatusOr<std::vector<int64_t>> IntegerList(const Json& value, const Where& where) {
  if (!value.is_array()) return where.Error("expected an array");
  std::vector<int64_t> list;
  list.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(int64_t integer, Integer(value[i], where.Index(i)));
    list.push_back(integer);
  }
  return list;
}

absl::StatusOr<Eigen::Vector3d> Point(const Json& value, const Where& where) {
  if (!value.is_object()) return where.Error("expected an object {x, y, z}");
  Eigen::Vector3d point;
  const char* const keys[] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    TRAJBENCH_ASSIGN_OR_RETURN(const Json* coordinate, Member(value, keys[axis], where));
    TRAJBENCH_ASSIGN_OR_RETURN(point[axis], Number(*coordinate, where.Field(keys[axis])));
  }
  return point;
}

// A non-empty point list.
absl::StatusOr<MapPoints> Points(const Json& value, const Where& where) {
  if (!value.is_array()) return where.Error("expected an array of points");
  if (value.empty()) return where.Error("expected at least one point");
  MapPoints points;
  points.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) {
    TRAJBENCH_ASSIGN_OR_RETURN(Eigen::Vector3d point, Point(value[i], where.Index(i)));
    points.push_back(point);
  }
  return points;
}

template <typename T, typename Parse>
absl::StatusOr<T> ParseMember(const Json& object, const char* key, const Where& where,
                              Parse parse) {
  TRAJBENCH_ASSIGN_OR_RETURN(const Json* value, Member(object, key, where));
  return parse(*value, where.Field(key));
}

absl::StatusOr<MapPoints> PointsMember(const Json& object, const char* key, const Where& where) {
  return ParseMember<MapPoints>(object, key, where, Points);
}

absl::StatusOr<std::string> StringMember(const Json& object, const char* key, const Where& where) {
  return ParseMember<std::string>(
      object, key, where, [](const Json& value, const Where& at) -> absl::StatusOr<std::string> {
        if (!value.is_string()) return at.Error("expected a string");
        return value.get<std::string>();
      });
}

absl::StatusOr<bool> BoolMember(const Json& object, const char* key, const Where& where) {
  return ParseMember<bool>(object, key, where,
                           [](const Json& value, const Where& at) -> absl::StatusOr<bool> {
                             if (!value.is_boolean()) return at.Error("expected a boolean");
                             return value.get<bool>();
                           });
}

// The element's id, which must equal its key.
absl::StatusOr<int64_t> ElementId(const Json& element, const std::string& key, const Where& where) {
  if (!element.is_object()) return where.Error("expected an object");
  TRAJBENCH_ASSIGN_OR_RETURN(int64_t id, ParseMember<int64_t>(element, "id", where, Integer));
  if (absl::StrCat(id) != key) {
    return where.Field("id").Error(absl::StrCat("id ", id, " differs from its key"));
  }
  return id;
}

absl::StatusOr<MapElementType> LaneType(const std::string& name, const Where& where) {
  if (name == "VEHICLE") return MapElementType::kVehicleLane;
  if (name == "BIKE") return MapElementType::kBikeLane;
  if (name == "BUS") return MapElementType::kBusLane;
  return where.Error(
      absl::StrCat("unknown lane type '", name, "' (expected VEHICLE, BIKE or BUS)"));
}

absl::StatusOr<std::vector<scene::RawLaneNeighbor>> Neighbors(const Json& lane, const char* key,
                                                              const Where& where) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::optional<int64_t> id, ParseMember<std::optional<int64_t>>(
                                                            lane, key, where, OptionalInteger));
  std::vector<scene::RawLaneNeighbor> neighbors;
  if (id.has_value()) {
    scene::RawLaneNeighbor neighbor;
    neighbor.feature_id = *id;
    neighbors.push_back(std::move(neighbor));
  }
  return neighbors;
}

absl::StatusOr<scene::RawLane> ParseLane(const Json& element, const std::string& key,
                                         const Where& where) {
  scene::RawLane lane;
  TRAJBENCH_ASSIGN_OR_RETURN(lane.id, ElementId(element, key, where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.is_intersection, BoolMember(element, "is_intersection", where));
  TRAJBENCH_ASSIGN_OR_RETURN(std::string lane_type, StringMember(element, "lane_type", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.type, LaneType(lane_type, where.Field("lane_type")));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.left_boundary,
                             PointsMember(element, "left_lane_boundary", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.right_boundary,
                             PointsMember(element, "right_lane_boundary", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.left_mark_type,
                             StringMember(element, "left_lane_mark_type", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.right_mark_type,
                             StringMember(element, "right_lane_mark_type", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.left_neighbors, Neighbors(element, "left_neighbor_id", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.right_neighbors, Neighbors(element, "right_neighbor_id", where));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.predecessors, ParseMember<std::vector<int64_t>>(
                                                    element, "predecessors", where, IntegerList));
  TRAJBENCH_ASSIGN_OR_RETURN(lane.successors, ParseMember<std::vector<int64_t>>(
                                                  element, "successors", where, IntegerList));
  if (element.contains("centerline")) {
    TRAJBENCH_ASSIGN_OR_RETURN(lane.centerline, PointsMember(element, "centerline", where));
    lane.centerline_source = scene::CenterlineSource::kStored;
  } else {
    absl::StatusOr<MapPoints> derived =
        A2CenterlineFromBoundaries(lane.left_boundary, lane.right_boundary);
    if (!derived.ok()) return where.Error(std::string(derived.status().message()));
    lane.centerline = *std::move(derived);
    lane.centerline_source = scene::CenterlineSource::kDerivedFromBoundaries;
  }
  return lane;
}

absl::StatusOr<scene::RawPolygon> ParseCrossing(const Json& element, const std::string& key,
                                                const Where& where) {
  scene::RawPolygon crossing;
  TRAJBENCH_ASSIGN_OR_RETURN(crossing.id, ElementId(element, key, where));
  TRAJBENCH_ASSIGN_OR_RETURN(crossing.polygon, PointsMember(element, "edge1", where));
  TRAJBENCH_ASSIGN_OR_RETURN(MapPoints edge2, PointsMember(element, "edge2", where));
  crossing.polygon.insert(crossing.polygon.end(), edge2.rbegin(), edge2.rend());
  return crossing;
}

absl::StatusOr<scene::RawPolygon> ParseDrivableArea(const Json& element, const std::string& key,
                                                    const Where& where) {
  scene::RawPolygon area;
  TRAJBENCH_ASSIGN_OR_RETURN(area.id, ElementId(element, key, where));
  TRAJBENCH_ASSIGN_OR_RETURN(area.polygon, PointsMember(element, "area_boundary", where));
  return area;
}

// Parses every element of the section `name` of the top-level object into `out`.
template <typename T, typename Parse>
absl::Status ParseSection(const Json& root, const char* name, const std::string& source,
                          Parse parse, std::vector<T>& out) {
  const auto section = root.find(name);
  if (section == root.end()) return Where{source, name}.Error("missing");
  if (!section->is_object()) return Where{source, name}.Error("expected an object keyed by id");
  out.reserve(section->size());
  for (auto it = section->begin(); it != section->end(); ++it) {
    const Where where{source, absl::StrCat(name, "[\"", it.key(), "\"]")};
    TRAJBENCH_ASSIGN_OR_RETURN(T element, parse(it.value(), it.key(), where));
    out.push_back(std::move(element));
  }
  return absl::OkStatus();
}

Json EncodePoints(const MapPoints& points) {
  Json list = Json::array();
  for (const Eigen::Vector3d& point : points) {
    Json encoded = Json::object();
    encoded["x"] = point.x();
    encoded["y"] = point.y();
    encoded["z"] = point.z();
    list.push_back(std::move(encoded));
  }
  return list;
}

const char* LaneTypeName(MapElementType type) {
  switch (type) {
    case MapElementType::kVehicleLane:
      return "VEHICLE";
    case MapElementType::kBikeLane:
      return "BIKE";
    case MapElementType::kBusLane:
      return "BUS";
    default:
      return "UNKNOWN";
  }
}

Json EncodeNeighbor(const std::vector<scene::RawLaneNeighbor>& neighbors) {
  if (neighbors.empty()) return nullptr;
  return neighbors.front().feature_id;
}

Json EncodeLane(const scene::RawLane& lane) {
  Json encoded = Json::object();
  if (lane.centerline_source == scene::CenterlineSource::kStored) {
    encoded["centerline"] = EncodePoints(lane.centerline);
  }
  encoded["id"] = lane.id;
  encoded["is_intersection"] = lane.is_intersection;
  encoded["lane_type"] = LaneTypeName(lane.type);
  encoded["left_lane_boundary"] = EncodePoints(lane.left_boundary);
  encoded["left_lane_mark_type"] = lane.left_mark_type;
  encoded["left_neighbor_id"] = EncodeNeighbor(lane.left_neighbors);
  encoded["predecessors"] = lane.predecessors;
  encoded["right_lane_boundary"] = EncodePoints(lane.right_boundary);
  encoded["right_lane_mark_type"] = lane.right_mark_type;
  encoded["right_neighbor_id"] = EncodeNeighbor(lane.right_neighbors);
  encoded["successors"] = lane.successors;
  return encoded;
}

Json EncodeCrossing(const scene::RawPolygon& crossing) {
  const size_t half = crossing.polygon.size() / 2;
  const MapPoints edge1(crossing.polygon.begin(), crossing.polygon.begin() + half);
  const MapPoints edge2(crossing.polygon.rbegin(), crossing.polygon.rend() - half);
  Json encoded = Json::object();
  encoded["edge1"] = EncodePoints(edge1);
  encoded["edge2"] = EncodePoints(edge2);
  encoded["id"] = crossing.id;
  return encoded;
}

Json EncodeDrivableArea(const scene::RawPolygon& area) {
  Json encoded = Json::object();
  encoded["area_boundary"] = EncodePoints(area.polygon);
  encoded["id"] = area.id;
  return encoded;
}

absl::Status CheckPoints(const MapPoints& points, const std::string& what) {
  if (points.empty()) return absl::InvalidArgumentError(absl::StrCat(what, ": no points"));
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat(what, "[", i, "]: not finite"));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckNeighbors(const std::vector<scene::RawLaneNeighbor>& neighbors,
                            const std::string& what) {
  if (neighbors.size() > 1) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": ", neighbors.size(), " neighbours, A2 holds at most one"));
  }
  for (const scene::RawLaneNeighbor& neighbor : neighbors) {
    if (neighbor.self_start_index != -1 || neighbor.self_end_index != -1 ||
        neighbor.neighbor_start_index != -1 || neighbor.neighbor_end_index != -1 ||
        !neighbor.boundaries.empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": A2 holds only the neighbour id (indices -1, no boundaries)"));
    }
  }
  return absl::OkStatus();
}

absl::Status CheckLane(const scene::RawLane& lane) {
  const std::string what = absl::StrCat("lane ", lane.id);
  if (!scene::IsLane(lane.type)) {
    return absl::InvalidArgumentError(
        absl::StrCat(what, ": type ", std::string(scene::MapElementTypeName(lane.type)),
                     " is not an A2 lane type"));
  }
  if (lane.wo_type != scene::WoLaneType::kUndefined || !lane.left_boundaries.empty() ||
      !lane.right_boundaries.empty() || lane.speed_limit.has_value() || lane.interpolating) {
    return absl::InvalidArgumentError(absl::StrCat(what, ": has WO-only fields"));
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckPoints(lane.centerline, absl::StrCat(what, " centerline")));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckPoints(lane.left_boundary, absl::StrCat(what, " left_lane_boundary")));
  TRAJBENCH_RETURN_IF_ERROR(
      CheckPoints(lane.right_boundary, absl::StrCat(what, " right_lane_boundary")));
  TRAJBENCH_RETURN_IF_ERROR(CheckNeighbors(lane.left_neighbors, absl::StrCat(what, " left")));
  TRAJBENCH_RETURN_IF_ERROR(CheckNeighbors(lane.right_neighbors, absl::StrCat(what, " right")));
  if (lane.centerline_source == scene::CenterlineSource::kDerivedFromBoundaries) {
    TRAJBENCH_ASSIGN_OR_RETURN(MapPoints derived,
                               A2CenterlineFromBoundaries(lane.left_boundary, lane.right_boundary));
    if (derived != lane.centerline) {
      return absl::InvalidArgumentError(
          absl::StrCat(what, ": derived centerline differs from the boundaries' midline"));
    }
  }
  return absl::OkStatus();
}

// Fails when two elements of one section share an id (the JSON keys would collide).
template <typename T>
absl::Status CheckUniqueIds(const std::vector<T>& elements, const char* section) {
  std::set<int64_t> ids;
  for (const T& element : elements) {
    if (!ids.insert(element.id).second) {
      return absl::InvalidArgumentError(
          absl::StrCat(section, ": id ", element.id, " appears more than once"));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<scene::RawMap> ParseA2MapJson(std::string_view json, const std::string& source) {
  const Json root = Json::parse(json.begin(), json.end(), nullptr, false);
  if (root.is_discarded()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": not valid JSON"));
  }
  if (!root.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat(source, ": expected a JSON object at the top"));
  }
  scene::RawMap map;
  TRAJBENCH_RETURN_IF_ERROR(
      ParseSection(root, "drivable_areas", source, ParseDrivableArea, map.drivable_areas));
  TRAJBENCH_RETURN_IF_ERROR(ParseSection(root, "lane_segments", source, ParseLane, map.lanes));
  TRAJBENCH_RETURN_IF_ERROR(
      ParseSection(root, "pedestrian_crossings", source, ParseCrossing, map.crosswalks));
  return map;
}

absl::StatusOr<scene::RawMap> ReadA2MapJson(const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::vector<uint8_t> bytes, ReadFileBytes(path));
  return ParseA2MapJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                        path);
}

std::string EncodeA2MapJson(const scene::RawMap& map) {
  Json root = Json::object();
  Json& areas = root["drivable_areas"] = Json::object();
  for (const scene::RawPolygon& area : map.drivable_areas) {
    areas[absl::StrCat(area.id)] = EncodeDrivableArea(area);
  }
  Json& lanes = root["lane_segments"] = Json::object();
  for (const scene::RawLane& lane : map.lanes) lanes[absl::StrCat(lane.id)] = EncodeLane(lane);
  Json& crossings = root["pedestrian_crossings"] = Json::object();
  for (const scene::RawPolygon& crossing : map.crosswalks) {
    crossings[absl::StrCat(crossing.id)] = EncodeCrossing(crossing);
  }
  return root.dump(-1, ' ', false, Json::error_handler_t::replace);
}

absl::Status CheckA2MapEncodable(const scene::RawMap& map) {
  if (!map.road_edges.empty() || !map.road_lines.empty() || !map.stop_signs.empty() ||
      !map.speed_bumps.empty() || !map.driveways.empty()) {
    return absl::InvalidArgumentError(
        "map has WO-only features (road edges, road lines, stop signs, speed bumps, driveways)");
  }
  TRAJBENCH_RETURN_IF_ERROR(CheckUniqueIds(map.lanes, "lane_segments"));
  TRAJBENCH_RETURN_IF_ERROR(CheckUniqueIds(map.crosswalks, "pedestrian_crossings"));
  TRAJBENCH_RETURN_IF_ERROR(CheckUniqueIds(map.drivable_areas, "drivable_areas"));
  for (const scene::RawLane& lane : map.lanes) TRAJBENCH_RETURN_IF_ERROR(CheckLane(lane));
  for (const scene::RawPolygon& crossing : map.crosswalks) {
    const std::string what = absl::StrCat("pedestrian crossing ", crossing.id);
    if (crossing.polygon.size() < 2) {
      return absl::InvalidArgumentError(absl::StrCat(what, ": fewer than 2 vertices"));
    }
    TRAJBENCH_RETURN_IF_ERROR(CheckPoints(crossing.polygon, what));
  }
  for (const scene::RawPolygon& area : map.drivable_areas) {
    TRAJBENCH_RETURN_IF_ERROR(CheckPoints(area.polygon, absl::StrCat("drivable area ", area.id)));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::argoverse2
