// WO motion files: TFRecord shards with one serialized Scenario per record, read into RawScenes
// (scenario_conversion.h) and written from them.
//
// WoScenarioFileReader streams a shard: Next() returns true and fills `*scene` with the next
// scene, false at a clean end of file, or an error; after an error every later Next() returns
// it again. Errors name the file and the byte offset of the record: TFRecord framing errors come
// from TfRecordReader (DataLoss), a record that does not parse as a Scenario is DataLoss, and a
// Scenario that does not convert keeps the InvalidArgument of RawSceneFromScenario. Unknown fields
// in a record are skipped. ReadWoScenarioFile reads every scene of a shard at once.
// WriteWoScenarioFile writes ScenarioFromRawScene of each scene, in order, one per record,
// truncating an existing file; errors name the file.
#ifndef TRAJBENCH_DATASETS_WAYMO_SCENARIO_FILE_H_
#define TRAJBENCH_DATASETS_WAYMO_SCENARIO_FILE_H_

#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"
#include "datasets/waymo/tfrecord_reader.h"

namespace trajbench::waymo {

class WoScenarioFileReader {
 public:
  static absl::StatusOr<WoScenarioFileReader> Open(std::string path);

  absl::StatusOr<bool> Next(scene::RawScene* scene);

  const std::string& path() const { return records_.path(); }

 private:
  explicit WoScenarioFileReader(TfRecordReader records) : records_(std::move(records)) {}

  TfRecordReader records_;
  std::string record_;
  absl::Status error_;
};

absl::StatusOr<std::vector<scene::RawScene>> ReadWoScenarioFile(const std::string& path);

absl::Status WriteWoScenarioFile(const std::vector<scene::RawScene>& scenes,
                                 const std::string& path);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SCENARIO_FILE_H_
