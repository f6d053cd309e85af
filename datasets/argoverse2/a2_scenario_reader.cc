#include "datasets/argoverse2/a2_scenario_reader.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_agent_type.h"
#include "datasets/argoverse2/a2_map_json.h"
#include "datasets/argoverse2/a2_time_axis.h"
#include "datasets/argoverse2/a2_track_id.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

template <typename T>
using Column = std::vector<std::optional<T>>;

constexpr char kScenarioPrefix[] = "scenario_";
constexpr char kScenarioSuffix[] = ".parquet";
constexpr char kMapPrefix[] = "log_map_archive_";
constexpr char kMapSuffix[] = ".json";

// The columns of a scenario table, one entry per row.
struct A2Columns {
  Column<bool> observed;
  Column<std::string> track_id;
  Column<std::string> object_type;
  Column<int64_t> object_category;
  Column<int64_t> timestep;
  Column<double> position_x;
  Column<double> position_y;
  Column<double> heading;
  Column<double> velocity_x;
  Column<double> velocity_y;
  Column<std::string> scenario_id;
  Column<double> start_timestamp;
  Column<double> end_timestamp;
  Column<int64_t> num_timestamps;
  Column<std::string> focal_track_id;
  Column<std::string> city;
  std::optional<Column<int64_t>> map_id;
  std::optional<Column<std::string>> slice_id;
};

// Names the table (and the scenario once known) in messages.
struct Context {
  std::string where;

  absl::Status Error(const std::string& what) const {
    return absl::InvalidArgumentError(absl::StrCat(where, ": ", what));
  }
  absl::Status RowError(int64_t row, const char* column, const std::string& what) const {
    return Error(absl::StrCat("row ", row, ", column ", column, ": ", what));
  }
};

template <typename T>
absl::Status CheckLength(const Column<T>& column, const char* name, int64_t num_rows,
                         const Context& context) {
  if (static_cast<int64_t>(column.size()) != num_rows) {
    return context.Error(
        absl::StrCat("column ", name, " has ", column.size(), " values for ", num_rows, " rows"));
  }
  return absl::OkStatus();
}

absl::StatusOr<A2Columns> ReadColumns(const ParquetTable& table, const Context& context) {
  A2Columns c;
  TRAJBENCH_ASSIGN_OR_RETURN(c.observed, BoolColumn(table, "observed"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.track_id, StringColumn(table, "track_id"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.object_type, StringColumn(table, "object_type"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.object_category, Int64Column(table, "object_category"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.timestep, Int64Column(table, "timestep"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.position_x, DoubleColumn(table, "position_x"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.position_y, DoubleColumn(table, "position_y"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.heading, DoubleColumn(table, "heading"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.velocity_x, DoubleColumn(table, "velocity_x"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.velocity_y, DoubleColumn(table, "velocity_y"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.scenario_id, StringColumn(table, "scenario_id"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.start_timestamp, DoubleColumn(table, "start_timestamp"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.end_timestamp, DoubleColumn(table, "end_timestamp"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.num_timestamps, Int64Column(table, "num_timestamps"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.focal_track_id, StringColumn(table, "focal_track_id"));
  TRAJBENCH_ASSIGN_OR_RETURN(c.city, StringColumn(table, "city"));
  if (table.Find("map_id") != nullptr) {
    TRAJBENCH_ASSIGN_OR_RETURN(c.map_id, Int64Column(table, "map_id"));
  }
  if (table.Find("slice_id") != nullptr) {
    TRAJBENCH_ASSIGN_OR_RETURN(c.slice_id, StringColumn(table, "slice_id"));
  }
  const int64_t n = table.num_rows;
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.observed, "observed", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.track_id, "track_id", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.object_type, "object_type", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.object_category, "object_category", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.timestep, "timestep", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.position_x, "position_x", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.position_y, "position_y", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.heading, "heading", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.velocity_x, "velocity_x", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.velocity_y, "velocity_y", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.scenario_id, "scenario_id", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.start_timestamp, "start_timestamp", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.end_timestamp, "end_timestamp", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.num_timestamps, "num_timestamps", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.focal_track_id, "focal_track_id", n, context));
  TRAJBENCH_RETURN_IF_ERROR(CheckLength(c.city, "city", n, context));
  if (c.map_id.has_value()) {
    TRAJBENCH_RETURN_IF_ERROR(CheckLength(*c.map_id, "map_id", n, context));
  }
  if (c.slice_id.has_value()) {
    TRAJBENCH_RETURN_IF_ERROR(CheckLength(*c.slice_id, "slice_id", n, context));
  }
  return c;
}

template <typename T>
bool SameValue(const std::optional<T>& a, const std::optional<T>& b) {
  if constexpr (std::is_floating_point_v<T>) {
    if (a.has_value() && b.has_value() && std::isnan(*a) && std::isnan(*b)) return true;
  }
  return a == b;
}

// The value every row holds (nullopt when null throughout); fails when rows differ.
template <typename T>
absl::StatusOr<std::optional<T>> ScenarioValue(const Column<T>& column, const char* name,
                                               const Context& context) {
  for (size_t row = 1; row < column.size(); ++row) {
    if (!SameValue(column[row], column[0])) {
      return context.RowError(static_cast<int64_t>(row), name,
                              "differs from row 0 (a per-scenario column must be constant)");
    }
  }
  return column.empty() ? std::nullopt : column[0];
}

// ScenarioValue for a column that must not be null.
template <typename T>
absl::StatusOr<T> RequiredScenarioValue(const Column<T>& column, const char* name,
                                        const Context& context) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::optional<T> value, ScenarioValue(column, name, context));
  if (!value.has_value()) return context.RowError(0, name, "null");
  return *std::move(value);
}

template <typename T>
absl::StatusOr<T> RowValue(const Column<T>& column, int64_t row, const char* name,
                           const Context& context) {
  if (!column[row].has_value()) return context.RowError(row, name, "null");
  return *column[row];
}

// Fills the per-scenario fields of `scene` and returns num_timestamps.
absl::StatusOr<int64_t> ReadScenarioColumns(const A2Columns& c, Context& context,
                                            scene::RawScene& scene) {
  TRAJBENCH_ASSIGN_OR_RETURN(scene.scenario_id,
                             RequiredScenarioValue(c.scenario_id, "scenario_id", context));
  context.where = absl::StrCat(context.where, " (scenario ", scene.scenario_id, ")");
  TRAJBENCH_ASSIGN_OR_RETURN(scene.a2.start_timestamp_ns,
                             RequiredScenarioValue(c.start_timestamp, "start_timestamp", context));
  TRAJBENCH_ASSIGN_OR_RETURN(scene.a2.end_timestamp_ns,
                             RequiredScenarioValue(c.end_timestamp, "end_timestamp", context));
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t num_timestamps,
                             RequiredScenarioValue(c.num_timestamps, "num_timestamps", context));
  if (num_timestamps < 1 || num_timestamps > kA2MaxTimestamps) {
    return context.RowError(0, "num_timestamps",
                            absl::StrCat(num_timestamps, " is not in [1, ", kA2MaxTimestamps, "]"));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(scene.map_name, RequiredScenarioValue(c.city, "city", context));
  if (c.map_id.has_value()) {
    TRAJBENCH_ASSIGN_OR_RETURN(std::optional<int64_t> map_id,
                               ScenarioValue(*c.map_id, "map_id", context));
    if (map_id.has_value()) scene.a2.map_id = static_cast<uint64_t>(*map_id);
  }
  if (c.slice_id.has_value()) {
    TRAJBENCH_ASSIGN_OR_RETURN(scene.a2.slice_id, ScenarioValue(*c.slice_id, "slice_id", context));
  }
  scene.timestamps_seconds =
      A2TimestampsSeconds(scene.a2.start_timestamp_ns, scene.a2.end_timestamp_ns, num_timestamps);
  return num_timestamps;
}

// Adds the state of row `row` to its track (created at its first row).
absl::Status AddRow(const A2Columns& c, int64_t row, int64_t num_timestamps, const Context& context,
                    std::unordered_map<std::string, int>& track_index,
                    std::vector<std::vector<int64_t>>& state_rows, scene::RawScene& scene) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::string track_id, RowValue(c.track_id, row, "track_id", context));
  TRAJBENCH_ASSIGN_OR_RETURN(std::string type,
                             RowValue(c.object_type, row, "object_type", context));
  TRAJBENCH_ASSIGN_OR_RETURN(int64_t category,
                             RowValue(c.object_category, row, "object_category", context));
  TRAJBENCH_ASSIGN_OR_RETURN(int64_t step, RowValue(c.timestep, row, "timestep", context));
  TRAJBENCH_ASSIGN_OR_RETURN(bool observed, RowValue(c.observed, row, "observed", context));
  scene::RawState state;
  state.valid = true;
  TRAJBENCH_ASSIGN_OR_RETURN(state.x, RowValue(c.position_x, row, "position_x", context));
  TRAJBENCH_ASSIGN_OR_RETURN(state.y, RowValue(c.position_y, row, "position_y", context));
  TRAJBENCH_ASSIGN_OR_RETURN(state.heading, RowValue(c.heading, row, "heading", context));
  TRAJBENCH_ASSIGN_OR_RETURN(state.vx, RowValue(c.velocity_x, row, "velocity_x", context));
  TRAJBENCH_ASSIGN_OR_RETURN(state.vy, RowValue(c.velocity_y, row, "velocity_y", context));
  if (category < std::numeric_limits<int32_t>::min() ||
      category > std::numeric_limits<int32_t>::max()) {
    return context.RowError(row, "object_category", absl::StrCat(category, " is not an int32"));
  }
  if (step < 0 || step >= num_timestamps) {
    return context.RowError(row, "timestep",
                            absl::StrCat(step, " is not in [0, ", num_timestamps, ")"));
  }
  if (observed != (step <= kA2CurrentStep)) {
    return context.RowError(row, "observed",
                            absl::StrCat(observed ? "true" : "false", " at timestep ", step,
                                         " (the observed window ends at ", kA2CurrentStep, ")"));
  }
  const auto [it, inserted] = track_index.try_emplace(track_id, scene.tracks.size());
  if (inserted) {
    if (static_cast<int64_t>(scene.tracks.size() + 1) * num_timestamps > kA2MaxStates) {
      return context.RowError(row, "track_id",
                              absl::StrCat("more than ", kA2MaxStates, " track states"));
    }
    scene::RawTrack track;
    track.native_id = track_id;
    track.numeric_id = A2NumericTrackId(track_id);
    track.native_type = type;
    track.type = A2AgentType(type);
    track.a2_category = static_cast<scene::A2TrackCategory>(category);
    track.states.resize(num_timestamps);
    scene.tracks.push_back(std::move(track));
    state_rows.emplace_back(num_timestamps, -1);
  }
  scene::RawTrack& track = scene.tracks[it->second];
  if (track.native_type != type) {
    return context.RowError(row, "object_type",
                            absl::StrCat("'", type, "' differs from '", track.native_type,
                                         "' earlier in track ", track_id));
  }
  if (static_cast<int64_t>(*track.a2_category) != category) {
    return context.RowError(
        row, "object_category",
        absl::StrCat(category, " differs from ", static_cast<int64_t>(*track.a2_category),
                     " earlier in track ", track_id));
  }
  int64_t& first_row = state_rows[it->second][step];
  if (first_row >= 0) {
    return context.RowError(row, "timestep",
                            absl::StrCat("track ", track_id, " timestep ", step,
                                         " appears again (first at row ", first_row, ")"));
  }
  first_row = row;
  track.states[step] = state;
  return absl::OkStatus();
}

int FindTrack(const scene::RawScene& scene, const std::string& native_id) {
  for (size_t i = 0; i < scene.tracks.size(); ++i) {
    if (scene.tracks[i].native_id == native_id) return static_cast<int>(i);
  }
  return -1;
}

bool HasAffixes(const std::string& name, const std::string& prefix, const std::string& suffix) {
  return name.size() > prefix.size() + suffix.size() && name.starts_with(prefix) &&
         name.ends_with(suffix);
}

std::string Infix(const std::string& name, const std::string& prefix, const std::string& suffix) {
  return name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
}

}  // namespace

absl::StatusOr<scene::RawScene> RawSceneFromA2Table(const ParquetTable& table, scene::RawMap map) {
  Context context{table.source};
  if (table.num_rows <= 0) return context.Error("no rows");
  TRAJBENCH_ASSIGN_OR_RETURN(const A2Columns columns, ReadColumns(table, context));
  scene::RawScene scene;
  scene.dataset = scene::DatasetId::kArgoverse2;
  scene.current_step = kA2CurrentStep;
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t num_timestamps,
                             ReadScenarioColumns(columns, context, scene));
  TRAJBENCH_ASSIGN_OR_RETURN(
      const std::string focal_track_id,
      RequiredScenarioValue(columns.focal_track_id, "focal_track_id", context));
  std::unordered_map<std::string, int> track_index;
  std::vector<std::vector<int64_t>> state_rows;
  for (int64_t row = 0; row < table.num_rows; ++row) {
    TRAJBENCH_RETURN_IF_ERROR(
        AddRow(columns, row, num_timestamps, context, track_index, state_rows, scene));
  }
  scene.ego_track_index = FindTrack(scene, "AV");
  scene.focal_track_index = FindTrack(scene, focal_track_id);
  if (scene.focal_track_index < 0) {
    return context.RowError(0, "focal_track_id",
                            absl::StrCat("'", focal_track_id, "' names no track"));
  }
  scene.map = std::move(map);
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateRawScene(scene));
  return scene;
}

absl::StatusOr<scene::RawScene> ReadA2Scenario(const std::string& parquet_path,
                                               const std::string& map_path) {
  TRAJBENCH_ASSIGN_OR_RETURN(ParquetTable table, ReadParquetFile(parquet_path));
  TRAJBENCH_ASSIGN_OR_RETURN(scene::RawMap map, ReadA2MapJson(map_path));
  return RawSceneFromA2Table(table, std::move(map));
}

absl::StatusOr<scene::RawScene> ReadA2ScenarioDir(const std::string& dir) {
  std::error_code error;
  std::filesystem::directory_iterator it(dir, error);
  if (error) {
    return absl::NotFoundError(absl::StrCat(dir, ": cannot list the directory: ", error.message()));
  }
  std::vector<std::string> scenario_files;
  std::vector<std::string> map_files;
  for (; it != std::filesystem::directory_iterator(); it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (HasAffixes(name, kScenarioPrefix, kScenarioSuffix)) scenario_files.push_back(name);
    if (HasAffixes(name, kMapPrefix, kMapSuffix)) map_files.push_back(name);
  }
  if (error) {
    return absl::NotFoundError(absl::StrCat(dir, ": cannot list the directory: ", error.message()));
  }
  if (scenario_files.size() != 1 || map_files.size() != 1) {
    return absl::NotFoundError(absl::StrCat(
        dir, ": expected one scenario_<id>.parquet and one log_map_archive_<id>.json, found ",
        scenario_files.size(), " and ", map_files.size()));
  }
  const std::string id = Infix(scenario_files[0], kScenarioPrefix, kScenarioSuffix);
  const std::string map_id = Infix(map_files[0], kMapPrefix, kMapSuffix);
  if (id != map_id) {
    return absl::InvalidArgumentError(absl::StrCat(dir, ": ", scenario_files[0], " and ",
                                                   map_files[0], " name different scenarios"));
  }
  const std::filesystem::path base(dir);
  TRAJBENCH_ASSIGN_OR_RETURN(
      scene::RawScene scene,
      ReadA2Scenario((base / scenario_files[0]).string(), (base / map_files[0]).string()));
  if (scene.scenario_id != id) {
    return absl::InvalidArgumentError(
        absl::StrCat(dir, ": ", scenario_files[0], " holds scenario_id ", scene.scenario_id));
  }
  return scene;
}

}  // namespace trajbench::argoverse2
