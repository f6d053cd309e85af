#include "datasets/waymo/scenario_file.h"

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/tfrecord_writer.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {

absl::StatusOr<WoScenarioFileReader> WoScenarioFileReader::Open(std::string path) {
  TRAJBENCH_ASSIGN_OR_RETURN(TfRecordReader records, TfRecordReader::Open(std::move(path)));
  return WoScenarioFileReader(std::move(records));
}

absl::StatusOr<bool> WoScenarioFileReader::Next(scene::RawScene* scene) {
  if (!error_.ok()) return error_;
  const absl::StatusOr<bool> more = records_.Next(&record_);
  if (!more.ok()) {
    error_ = more.status();
    return error_;
  }
  if (!*more) return false;
  const std::string where =
      absl::StrCat(records_.path(), ": record at offset ", records_.record_offset());
  Scenario scenario;
  if (!scenario.ParseFromString(record_)) {
    error_ = absl::DataLossError(
        absl::StrCat(where, " (", record_.size(), " bytes) does not parse as a WO Scenario"));
    return error_;
  }
  absl::StatusOr<scene::RawScene> converted = RawSceneFromScenario(scenario);
  if (!converted.ok()) {
    error_ = absl::Status(converted.status().code(),
                          absl::StrCat(where, ": ", converted.status().message()));
    return error_;
  }
  *scene = std::move(converted).value();
  return true;
}

absl::StatusOr<std::vector<scene::RawScene>> ReadWoScenarioFile(const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(WoScenarioFileReader reader, WoScenarioFileReader::Open(path));
  std::vector<scene::RawScene> scenes;
  while (true) {
    scene::RawScene scene;
    TRAJBENCH_ASSIGN_OR_RETURN(const bool more, reader.Next(&scene));
    if (!more) break;
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

absl::Status WriteWoScenarioFile(const std::vector<scene::RawScene>& scenes,
                                 const std::string& path) {
  TRAJBENCH_ASSIGN_OR_RETURN(TfRecordWriter writer, TfRecordWriter::Create(path));
  std::string bytes;
  for (const scene::RawScene& scene : scenes) {
    if (!ScenarioFromRawScene(scene).SerializeToString(&bytes)) {
      return absl::InternalError(absl::StrCat(path, ": scene '", scene.scenario_id,
                                              "' does not serialize as a WO Scenario"));
    }
    TRAJBENCH_RETURN_IF_ERROR(writer.Write(bytes));
  }
  return writer.Close();
}

}  // namespace trajbench::waymo
