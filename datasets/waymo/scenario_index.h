// Random access to the scenarios of a set of WO scenario shards, for scoring a submission that
// names scenarios in any order without holding the scenes in memory.
//
// ScenarioIndex::Build makes one pass over every shard (TFRecord framing CRC-checked by
// TfRecordReader) and records, for each scenario_id, the shard and the byte offset of the header
// of its record; only the scenario_id field of each record is decoded. A scenario_id that occurs
// twice is InvalidArgument naming the id and both places (shard and offset); a record without a
// scenario_id, or whose fields do not decode, is DataLoss naming the shard and offset; framing
// errors keep the TfRecordReader error. `progress(shards_done, shards_total)` (optional) is called
// after each shard. Read() reads one indexed record again (ReadTfRecordAt) and converts it
// (RawSceneFromScenario); it is NotFound for an id that is not indexed and DataLoss when the
// record found there holds another scenario (the shard changed since the index was built).
// A built index is immutable: Find() and Read() are safe to call from several threads.
//
// ReadTfRecordAt reads the record whose header starts at `offset` of the TFRecord file `path`
// (TfRecordReader::Seek, then Next, with all its checks: both CRCs, lengths against the file size
// before any allocation); errors name the file and the offset: DataLoss for a bad or missing
// record, OutOfRange for an offset beyond the end (I/O errors carry their errno code).
#ifndef TRAJBENCH_DATASETS_WAYMO_SCENARIO_INDEX_H_
#define TRAJBENCH_DATASETS_WAYMO_SCENARIO_INDEX_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/scene/raw_scene.h"

namespace trajbench::waymo {

struct ScenarioLocation {
  std::string shard;
  uint64_t offset = 0;  // of the record header
};

class ScenarioIndex {
 public:
  static absl::StatusOr<ScenarioIndex> Build(
      const std::vector<std::string>& shards,
      const std::function<void(int64_t, int64_t)>& progress = {});

  // The location of `scenario_id`, or nullptr when it is not indexed.
  const ScenarioLocation* Find(const std::string& scenario_id) const;

  absl::StatusOr<scene::RawScene> Read(const std::string& scenario_id) const;

  int64_t size() const { return static_cast<int64_t>(locations_.size()); }

  // Every indexed scenario_id with its location, ordered by id.
  const std::map<std::string, ScenarioLocation>& locations() const { return locations_; }

 private:
  std::map<std::string, ScenarioLocation> locations_;
};

absl::StatusOr<std::string> ReadTfRecordAt(const std::string& path, uint64_t offset);

}  // namespace trajbench::waymo

#endif  // TRAJBENCH_DATASETS_WAYMO_SCENARIO_INDEX_H_
