#include "datasets/argoverse2/a2_scenario_writer.h"

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/a2_agent_type.h"
#include "datasets/argoverse2/a2_map_json.h"
#include "datasets/argoverse2/a2_scenario_reader.h"
#include "datasets/argoverse2/a2_time_axis.h"
#include "datasets/argoverse2/a2_track_id.h"
#include "datasets/argoverse2/parquet_writer.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

absl::Status Unwritable(const scene::RawScene& scene, const std::string& what) {
  return absl::InvalidArgumentError(
      absl::StrCat("scenario '", scene.scenario_id, "' cannot be written as A2: ", what));
}

bool IsZeroState(const scene::RawState& state) {
  return !state.valid && state.x == 0.0 && state.y == 0.0 && state.z == 0.0 &&
         state.heading == 0.0 && state.vx == 0.0 && state.vy == 0.0 && state.length == 0.0 &&
         state.width == 0.0 && state.height == 0.0;
}

absl::Status CheckTrack(const scene::RawScene& scene, int index) {
  const scene::RawTrack& track = scene.tracks[index];
  const std::string what = absl::StrCat("track ", index, " ('", track.native_id, "')");
  if (!track.a2_category.has_value()) return Unwritable(scene, absl::StrCat(what, ": no category"));
  if (track.numeric_id != A2NumericTrackId(track.native_id)) {
    return Unwritable(scene, absl::StrCat(what, ": numeric_id ", track.numeric_id,
                                          " is not the numeric form of its native id"));
  }
  if (track.type != A2AgentType(track.native_type)) {
    return Unwritable(scene, absl::StrCat(what, ": type ", std::string(AgentTypeName(track.type)),
                                          " is not the mapping of '", track.native_type, "'"));
  }
  bool any_valid = false;
  for (size_t step = 0; step < track.states.size(); ++step) {
    const scene::RawState& state = track.states[step];
    if (state.valid) {
      any_valid = true;
      if (state.z != 0.0 || state.length != 0.0 || state.width != 0.0 || state.height != 0.0) {
        return Unwritable(scene, absl::StrCat(what, " step ", step,
                                              ": A2 has no z and no box sizes (they must be 0)"));
      }
    } else if (!IsZeroState(state)) {
      return Unwritable(scene,
                        absl::StrCat(what, " step ", step, ": an invalid state must be all zero"));
    }
  }
  if (!any_valid) return Unwritable(scene, absl::StrCat(what, ": no valid state"));
  return absl::OkStatus();
}

int AvTrackIndex(const scene::RawScene& scene) {
  for (size_t i = 0; i < scene.tracks.size(); ++i) {
    if (scene.tracks[i].native_id == "AV") return static_cast<int>(i);
  }
  return -1;
}

absl::Status WriteTextFile(const std::string& text, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": cannot open for writing"));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": write failed"));
  return absl::OkStatus();
}

}  // namespace

absl::Status CheckA2Writable(const scene::RawScene& scene) {
  if (scene.dataset != scene::DatasetId::kArgoverse2) {
    return Unwritable(scene, "not an A2 scene");
  }
  const std::string& id = scene.scenario_id;
  if (id.empty() || id == "." || id == ".." || id.find('/') != std::string::npos ||
      id.find('\0') != std::string::npos) {
    return Unwritable(scene, "the scenario id is not usable as a file name");
  }
  TRAJBENCH_RETURN_IF_ERROR(scene::ValidateRawScene(scene));
  if (scene.current_step != kA2CurrentStep) {
    return Unwritable(
        scene, absl::StrCat("current_step ", scene.current_step, " is not ", kA2CurrentStep));
  }
  const int64_t num_steps = static_cast<int64_t>(scene.timestamps_seconds.size());
  if (num_steps > kA2MaxTimestamps) {
    return Unwritable(scene, absl::StrCat(num_steps, " steps, more than ", kA2MaxTimestamps));
  }
  const std::vector<double> axis =
      A2TimestampsSeconds(scene.a2.start_timestamp_ns, scene.a2.end_timestamp_ns, num_steps);
  for (int64_t step = 0; step < num_steps; ++step) {
    if (axis[step] != scene.timestamps_seconds[step]) {
      return Unwritable(scene, absl::StrCat("timestamps_seconds[", step,
                                            "] is not the A2 time "
                                            "axis of a2.start/end_timestamp_ns"));
    }
  }
  if (scene.focal_track_index < 0) return Unwritable(scene, "no focal track");
  if (scene.ego_track_index != AvTrackIndex(scene)) {
    return Unwritable(scene, absl::StrCat("ego_track_index ", scene.ego_track_index,
                                          " is not the index of the \"AV\" track"));
  }
  if (!scene.tracks_to_predict.empty() || !scene.objects_of_interest.empty() ||
      !scene.dynamic_map_states.empty()) {
    return Unwritable(scene,
                      "has WO-only fields (tracks_to_predict, objects_of_interest, "
                      "dynamic_map_states)");
  }
  for (int i = 0; i < static_cast<int>(scene.tracks.size()); ++i) {
    TRAJBENCH_RETURN_IF_ERROR(CheckTrack(scene, i));
  }
  if (absl::Status map = CheckA2MapEncodable(scene.map); !map.ok()) {
    return Unwritable(scene, absl::StrCat("map: ", map.message()));
  }
  return absl::OkStatus();
}

ParquetTable A2TableFromRawScene(const scene::RawScene& scene) {
  std::vector<std::optional<bool>> observed;
  std::vector<std::optional<std::string>> track_id, object_type;
  std::vector<std::optional<int64_t>> object_category, timestep;
  std::vector<std::optional<double>> position_x, position_y, heading, velocity_x, velocity_y;
  for (const scene::RawTrack& track : scene.tracks) {
    for (size_t step = 0; step < track.states.size(); ++step) {
      const scene::RawState& state = track.states[step];
      if (!state.valid) continue;
      observed.push_back(static_cast<int>(step) <= kA2CurrentStep);
      track_id.push_back(track.native_id);
      object_type.push_back(track.native_type);
      object_category.push_back(
          track.a2_category.has_value()
              ? std::optional<int64_t>(static_cast<int64_t>(*track.a2_category))
              : std::nullopt);
      timestep.push_back(static_cast<int64_t>(step));
      position_x.push_back(state.x);
      position_y.push_back(state.y);
      heading.push_back(state.heading);
      velocity_x.push_back(state.vx);
      velocity_y.push_back(state.vy);
    }
  }
  const size_t rows = observed.size();
  const auto repeat = [rows](auto value) { return std::vector(rows, value); };
  const int focal = scene.focal_track_index;
  const std::optional<std::string> focal_id =
      focal >= 0 && focal < static_cast<int>(scene.tracks.size())
          ? std::optional<std::string>(scene.tracks[focal].native_id)
          : std::nullopt;
  ParquetTable table;
  table.source = absl::StrCat("scenario ", scene.scenario_id);
  table.num_rows = static_cast<int64_t>(rows);
  table.columns = {
      MakeBoolColumn("observed", std::move(observed)),
      MakeStringColumn("track_id", std::move(track_id)),
      MakeStringColumn("object_type", std::move(object_type)),
      MakeInt64Column("object_category", std::move(object_category)),
      MakeInt64Column("timestep", std::move(timestep)),
      MakeDoubleColumn("position_x", std::move(position_x)),
      MakeDoubleColumn("position_y", std::move(position_y)),
      MakeDoubleColumn("heading", std::move(heading)),
      MakeDoubleColumn("velocity_x", std::move(velocity_x)),
      MakeDoubleColumn("velocity_y", std::move(velocity_y)),
      MakeStringColumn("scenario_id", repeat(std::optional<std::string>(scene.scenario_id))),
      MakeDoubleColumn("start_timestamp",
                       repeat(std::optional<double>(scene.a2.start_timestamp_ns))),
      MakeDoubleColumn("end_timestamp", repeat(std::optional<double>(scene.a2.end_timestamp_ns))),
      MakeInt64Column(
          "num_timestamps",
          repeat(std::optional<int64_t>(static_cast<int64_t>(scene.timestamps_seconds.size())))),
      MakeStringColumn("focal_track_id", repeat(focal_id)),
      MakeStringColumn("city", repeat(std::optional<std::string>(scene.map_name))),
      MakeUint64Column("map_id", repeat(scene.a2.map_id)),
      MakeStringColumn("slice_id", repeat(scene.a2.slice_id)),
  };
  return table;
}

absl::Status WriteA2ScenarioDir(const scene::RawScene& scene, const std::string& out_dir) {
  TRAJBENCH_RETURN_IF_ERROR(CheckA2Writable(scene));
  const std::filesystem::path dir = std::filesystem::path(out_dir) / scene.scenario_id;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return absl::UnavailableError(
        absl::StrCat(dir.string(), ": cannot create the directory: ", error.message()));
  }
  const std::string parquet_path =
      (dir / absl::StrCat("scenario_", scene.scenario_id, ".parquet")).string();
  const std::string map_path =
      (dir / absl::StrCat("log_map_archive_", scene.scenario_id, ".json")).string();
  TRAJBENCH_RETURN_IF_ERROR(WriteParquetFile(A2TableFromRawScene(scene), parquet_path));
  return WriteTextFile(EncodeA2MapJson(scene.map), map_path);
}

}  // namespace trajbench::argoverse2
