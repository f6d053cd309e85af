#include "datasets/waymo/scenario_index.h"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>

#include <climits>
#include <string_view>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "datasets/waymo/scenario_conversion.h"
#include "datasets/waymo/tfrecord_reader.h"
#include "waymo/scenario.pb.h"

namespace trajbench::waymo {
namespace {

using google::protobuf::internal::WireFormatLite;

// Field number of Scenario.scenario_id (reference/waymo.md section 2).
constexpr int kScenarioIdField = 5;

std::string Where(const std::string& path, uint64_t offset) {
  return absl::StrCat(path, ": record at offset ", offset);
}

// The scenario_id of a serialized Scenario, decoding no other field (the last occurrence wins, as
// in a full parse), empty when the field is absent; false when the fields do not decode.
bool ScanScenarioId(const std::string& record, std::string* scenario_id) {
  if (record.size() > static_cast<size_t>(INT_MAX)) return false;
  google::protobuf::io::CodedInputStream input(reinterpret_cast<const uint8_t*>(record.data()),
                                               static_cast<int>(record.size()));
  scenario_id->clear();
  while (true) {
    const uint32_t tag = input.ReadTag();
    if (tag == 0) return input.CurrentPosition() == static_cast<int>(record.size());
    if (WireFormatLite::GetTagFieldNumber(tag) == kScenarioIdField &&
        WireFormatLite::GetTagWireType(tag) == WireFormatLite::WIRETYPE_LENGTH_DELIMITED) {
      if (!WireFormatLite::ReadString(&input, scenario_id)) return false;
    } else if (!WireFormatLite::SkipField(&input, tag)) {
      return false;
    }
  }
}

}  // namespace

absl::StatusOr<std::string> ReadTfRecordAt(const std::string& path, uint64_t offset) {
  TRAJBENCH_ASSIGN_OR_RETURN(TfRecordReader reader, TfRecordReader::Open(path));
  TRAJBENCH_RETURN_IF_ERROR(reader.Seek(offset));
  std::string record;
  TRAJBENCH_ASSIGN_OR_RETURN(const bool found, reader.Next(&record));
  if (!found) {
    return absl::DataLossError(
        absl::StrCat(Where(path, offset), ": no record there (the file ends at that offset)"));
  }
  return record;
}

absl::StatusOr<ScenarioIndex> ScenarioIndex::Build(
    const std::vector<std::string>& shards, const std::function<void(int64_t, int64_t)>& progress) {
  ScenarioIndex index;
  std::string record;
  std::string scenario_id;
  for (size_t shard = 0; shard < shards.size(); ++shard) {
    TRAJBENCH_ASSIGN_OR_RETURN(TfRecordReader reader, TfRecordReader::Open(shards[shard]));
    while (true) {
      TRAJBENCH_ASSIGN_OR_RETURN(const bool more, reader.Next(&record));
      if (!more) break;
      const std::string where = Where(reader.path(), reader.record_offset());
      if (!ScanScenarioId(record, &scenario_id)) {
        return absl::DataLossError(
            absl::StrCat(where, " (", record.size(), " bytes) does not decode as a WO Scenario"));
      }
      if (scenario_id.empty()) {
        return absl::DataLossError(absl::StrCat(where, ": the Scenario has no scenario_id"));
      }
      const auto [it, inserted] = index.locations_.try_emplace(
          scenario_id, ScenarioLocation{reader.path(), reader.record_offset()});
      if (!inserted) {
        return absl::InvalidArgumentError(
            absl::StrCat("scenario '", scenario_id, "' occurs twice in the truth: ",
                         Where(it->second.shard, it->second.offset), " and ", where));
      }
    }
    if (progress) {
      progress(static_cast<int64_t>(shard + 1), static_cast<int64_t>(shards.size()));
    }
  }
  return index;
}

const ScenarioLocation* ScenarioIndex::Find(const std::string& scenario_id) const {
  const auto it = locations_.find(scenario_id);
  return it == locations_.end() ? nullptr : &it->second;
}

absl::StatusOr<scene::RawScene> ScenarioIndex::Read(const std::string& scenario_id) const {
  const ScenarioLocation* location = Find(scenario_id);
  if (location == nullptr) {
    return absl::NotFoundError(
        absl::StrCat("scenario '", scenario_id, "' is not in the truth shards"));
  }
  const std::string where = Where(location->shard, location->offset);
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string record,
                             ReadTfRecordAt(location->shard, location->offset));
  Scenario scenario;
  if (!scenario.ParseFromString(record)) {
    return absl::DataLossError(
        absl::StrCat(where, " (", record.size(), " bytes) does not parse as a WO Scenario"));
  }
  if (scenario.scenario_id() != scenario_id) {
    return absl::DataLossError(absl::StrCat(where, ": holds scenario '", scenario.scenario_id(),
                                            "' where the index expects '", scenario_id,
                                            "' (the shard changed since it was indexed)"));
  }
  absl::StatusOr<scene::RawScene> raw = RawSceneFromScenario(scenario);
  if (!raw.ok()) {
    return absl::Status(raw.status().code(),
                        absl::StrCat(where, ": ", std::string(raw.status().message())));
  }
  return raw;
}

}  // namespace trajbench::waymo
