#include "server/suites/suite_config.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "datasets/cache/scene_cache_reader.h"
#include "datasets/scene/status_macros.h"
#include "nlohmann/json.hpp"

namespace trajbench::suites {
namespace {

using nlohmann::json;

// Reads the fields of one JSON object, naming `where` (e.g. "suite 'x'") in every error.
class Fields {
 public:
  Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {}

  absl::Status Error(std::string_view field, std::string_view problem) const {
    return absl::InvalidArgumentError(
        absl::StrCat(where_, ": field '", std::string(field), "' ", std::string(problem)));
  }

  // Unknown keys are refused so that a misspelt optional field does not pass silently.
  absl::Status OnlyKnown(const std::set<std::string>& known) const {
    for (const auto& [key, value] : object_.items()) {
      if (known.count(key) == 0) {
        return absl::InvalidArgumentError(absl::StrCat(
            where_, ": unknown field '", key, "' (known: ", absl::StrJoin(known, ", "), ")"));
      }
    }
    return absl::OkStatus();
  }

  bool Has(const std::string& field) const { return object_.contains(field); }

  absl::StatusOr<std::string> String(const std::string& field, bool required,
                                     std::string fallback = "") const {
    if (!Has(field)) {
      if (required) return Error(field, "is missing");
      return fallback;
    }
    const json& value = object_.at(field);
    if (!value.is_string()) return Error(field, "must be a string");
    return value.get<std::string>();
  }

  // An integer in [min, max]; `fallback` when absent and not required.
  absl::StatusOr<int64_t> Integer(const std::string& field, bool required, int64_t fallback,
                                  int64_t min, int64_t max) const {
    if (!Has(field)) {
      if (required) return Error(field, "is missing");
      return fallback;
    }
    const json& value = object_.at(field);
    if (!value.is_number_integer()) return Error(field, "must be an integer");
    if (value.is_number_unsigned() &&
        value.get<uint64_t>() > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
      return Error(field, absl::StrCat("must be in [", min, ", ", max, "]"));
    }
    const int64_t number = value.get<int64_t>();
    if (number < min || number > max) {
      return Error(field, absl::StrCat("is ", number, ", must be in [", min, ", ", max, "]"));
    }
    return number;
  }

  absl::StatusOr<std::vector<std::string>> Strings(const std::string& field, bool required,
                                                   std::vector<std::string> fallback) const {
    if (!Has(field)) {
      if (required) return Error(field, "is missing");
      return fallback;
    }
    const json& value = object_.at(field);
    if (!value.is_array() || value.empty()) return Error(field, "must be a non-empty array");
    std::vector<std::string> strings;
    for (const json& item : value) {
      if (!item.is_string() || item.get<std::string>().empty()) {
        return Error(field, "must hold non-empty strings only");
      }
      strings.push_back(item.get<std::string>());
    }
    return strings;
  }

  absl::StatusOr<const json*> Object(const std::string& field) const {
    if (!Has(field)) return Error(field, "is missing");
    const json& value = object_.at(field);
    if (!value.is_object()) return Error(field, "must be an object");
    return &value;
  }

 private:
  const json& object_;
  std::string where_;
};

std::string Resolve(const std::filesystem::path& base, const std::string& path) {
  const std::filesystem::path p(path);
  return (p.is_absolute() ? p : base / p).lexically_normal().string();
}

absl::StatusOr<SuiteSplit> ParseSplit(const Fields& suite, const std::string& field,
                                      const std::string& where, const std::filesystem::path& base,
                                      homogenize::Task task, int horizon_steps) {
  TRAJBENCH_ASSIGN_OR_RETURN(const json* object, suite.Object(field));
  const Fields split(*object, absl::StrCat(where, " split '", field, "'"));
  TRAJBENCH_RETURN_IF_ERROR(split.OnlyKnown({"name", "cache"}));
  SuiteSplit result;
  TRAJBENCH_ASSIGN_OR_RETURN(result.name, split.String("name", true));
  if (result.name.empty()) return split.Error("name", "is empty");
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string cache, split.String("cache", true));
  if (cache.empty()) return split.Error("cache", "is empty");
  result.cache_path = Resolve(base, cache);
  if (!std::filesystem::exists(result.cache_path)) {
    return split.Error("cache",
                       absl::StrCat("names ", result.cache_path, ", which does not exist"));
  }
  absl::StatusOr<std::unique_ptr<cache::SceneCacheReader>> reader =
      cache::SceneCacheReader::Open(result.cache_path);
  if (!reader.ok()) {
    return split.Error("cache", absl::StrCat("cannot be read: ", reader.status().message()));
  }
  const cache::CacheHeader& header = (*reader)->header();
  if (header.task != homogenize::TaskName(task)) {
    return split.Error("cache",
                       absl::StrCat(result.cache_path, " holds task '", header.task,
                                    "', the suite's task is '", homogenize::TaskName(task), "'"));
  }
  if (header.horizon_steps < horizon_steps) {
    return split.Error("cache", absl::StrCat(result.cache_path, " has ", header.horizon_steps,
                                             " future steps, fewer than the suite's horizon_steps ",
                                             horizon_steps));
  }
  return result;
}

// Checks "metric": "<id|ood|delta>.<name>" with the name among `metrics` or "<subset>.<m>" for a
// subset of the suite and m among `metrics`.
absl::Status ParseHeadline(const Fields& fields, const std::string& text, SuiteConfig& suite) {
  const size_t dot = text.find('.');
  if (dot == std::string::npos) {
    return fields.Error("metric", absl::StrCat("'", text, "' must be <id|ood|delta>.<metric>"));
  }
  suite.headline_scope = text.substr(0, dot);
  suite.headline_metric = text.substr(dot + 1);
  if (suite.headline_scope != "id" && suite.headline_scope != "ood" &&
      suite.headline_scope != "delta") {
    return fields.Error("metric", absl::StrCat("'", text, "': scope '", suite.headline_scope,
                                               "' must be id, ood or delta"));
  }
  const auto known = [&suite](const std::string& name) {
    for (const std::string& metric : suite.metrics) {
      if (metric == name) return true;
    }
    return false;
  };
  const bool has_all = std::find(suite.subsets.begin(), suite.subsets.end(),
                                 eval::SubsetKind::kAll) != suite.subsets.end();
  if (has_all && known(suite.headline_metric)) return absl::OkStatus();
  const size_t subset_dot = suite.headline_metric.find('.');
  if (subset_dot != std::string::npos) {
    const std::string subset = suite.headline_metric.substr(0, subset_dot);
    for (const eval::SubsetKind kind : suite.subsets) {
      if (kind != eval::SubsetKind::kAll && eval::SubsetKindName(kind) == subset &&
          known(suite.headline_metric.substr(subset_dot + 1))) {
        return absl::OkStatus();
      }
    }
  }
  return fields.Error(
      "metric", absl::StrCat("'", text, "': '", suite.headline_metric, "' is not among 'metrics' (",
                             absl::StrJoin(suite.metrics, ", "),
                             "), nor one of them prefixed by a subset of the suite"));
}

absl::StatusOr<SuiteConfig> ParseSuite(const json& object, size_t index,
                                       const std::filesystem::path& base) {
  if (!object.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat("suites[", index, "] must be an object"));
  }
  std::string where = absl::StrCat("suites[", index, "]");
  if (object.contains("name") && object.at("name").is_string()) {
    where = absl::StrCat("suite '", object.at("name").get<std::string>(), "'");
  }
  const Fields fields(object, where);
  TRAJBENCH_RETURN_IF_ERROR(fields.OnlyKnown(
      {"name", "description", "task", "horizon_steps", "id", "ood", "metric", "order", "metrics",
       "subsets", "num_modes", "seed", "threads", "deadline_ms", "memory_limit_mb"}));
  SuiteConfig suite;
  TRAJBENCH_ASSIGN_OR_RETURN(suite.name, fields.String("name", true));
  if (suite.name.empty()) return fields.Error("name", "is empty");
  TRAJBENCH_ASSIGN_OR_RETURN(suite.description, fields.String("description", false));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string task, fields.String("task", true));
  absl::StatusOr<homogenize::Task> parsed_task = homogenize::ParseTask(task);
  if (!parsed_task.ok()) return fields.Error("task", std::string(parsed_task.status().message()));
  suite.task = *parsed_task;
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t horizon,
                             fields.Integer("horizon_steps", true, 0, 1, 100000));
  suite.horizon_steps = static_cast<int>(horizon);
  TRAJBENCH_ASSIGN_OR_RETURN(suite.metrics, fields.Strings("metrics", true, {}));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<std::string> subsets,
                             fields.Strings("subsets", false, {"all"}));
  suite.subsets.clear();
  for (const std::string& name : subsets) {
    absl::StatusOr<eval::SubsetKind> kind = eval::ParseSubsetKind(name);
    if (!kind.ok()) return fields.Error("subsets", std::string(kind.status().message()));
    for (const eval::SubsetKind seen : suite.subsets) {
      if (seen == *kind) return fields.Error("subsets", absl::StrCat("repeats '", name, "'"));
    }
    suite.subsets.push_back(*kind);
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string headline, fields.String("metric", true));
  TRAJBENCH_RETURN_IF_ERROR(ParseHeadline(fields, headline, suite));
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string order, fields.String("order", false, "asc"));
  if (order != "asc" && order != "desc") {
    return fields.Error("order", absl::StrCat("is '", order, "', must be asc or desc"));
  }
  suite.ascending = order == "asc";
  const int64_t default_modes = suite.task == homogenize::Task::kSimAgents ? 32 : 6;
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t modes,
                             fields.Integer("num_modes", false, default_modes, 1, 1024));
  suite.num_modes = static_cast<int>(modes);
  TRAJBENCH_ASSIGN_OR_RETURN(
      const int64_t seed, fields.Integer("seed", false, 0, 0, std::numeric_limits<int64_t>::max()));
  suite.seed = static_cast<uint64_t>(seed);
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t threads, fields.Integer("threads", false, 2, 1, 256));
  suite.threads = static_cast<int>(threads);
  TRAJBENCH_ASSIGN_OR_RETURN(const int64_t deadline,
                             fields.Integer("deadline_ms", false, 2000, 1, 3600000));
  suite.deadline_ms = static_cast<int>(deadline);
  TRAJBENCH_ASSIGN_OR_RETURN(suite.memory_limit_mb,
                             fields.Integer("memory_limit_mb", false, 4096, 1, int64_t{1} << 24));
  TRAJBENCH_ASSIGN_OR_RETURN(
      suite.id, ParseSplit(fields, "id", where, base, suite.task, suite.horizon_steps));
  if (object.contains("ood")) {
    TRAJBENCH_ASSIGN_OR_RETURN(
        suite.ood, ParseSplit(fields, "ood", where, base, suite.task, suite.horizon_steps));
  } else if (suite.headline_scope != "id") {
    return fields.Error("metric", absl::StrCat("'", headline,
                                               "' needs an 'ood' split; a suite without one "
                                               "ranks by id.<metric>"));
  }
  return suite;
}

absl::StatusOr<TruthSet> ParseTruth(const json& object, size_t index,
                                    const std::filesystem::path& base) {
  if (!object.is_object()) {
    return absl::InvalidArgumentError(absl::StrCat("truth[", index, "] must be an object"));
  }
  std::string where = absl::StrCat("truth[", index, "]");
  if (object.contains("name") && object.at("name").is_string()) {
    where = absl::StrCat("truth set '", object.at("name").get<std::string>(), "'");
  }
  const Fields fields(object, where);
  TRAJBENCH_RETURN_IF_ERROR(fields.OnlyKnown({"name", "dataset", "paths"}));
  TruthSet truth;
  TRAJBENCH_ASSIGN_OR_RETURN(truth.name, fields.String("name", true));
  if (truth.name.empty()) return fields.Error("name", "is empty");
  TRAJBENCH_ASSIGN_OR_RETURN(truth.dataset, fields.String("dataset", true));
  if (truth.dataset != "wo" && truth.dataset != "a2") {
    return fields.Error("dataset", absl::StrCat("is '", truth.dataset, "', must be wo or a2"));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::vector<std::string> paths,
                             fields.Strings("paths", true, {}));
  for (const std::string& path : paths) {
    truth.paths.push_back(Resolve(base, path));
    if (!std::filesystem::exists(truth.paths.back())) {
      return fields.Error("paths",
                          absl::StrCat("names ", truth.paths.back(), ", which does not exist"));
    }
  }
  return truth;
}

}  // namespace

const SuiteConfig* ServerConfig::FindSuite(const std::string& name) const {
  for (const SuiteConfig& suite : suites) {
    if (suite.name == name) return &suite;
  }
  return nullptr;
}

const TruthSet* ServerConfig::FindTruth(const std::string& name) const {
  for (const TruthSet& truth : truth_sets) {
    if (truth.name == name) return &truth;
  }
  return nullptr;
}

absl::StatusOr<ServerConfig> LoadServerConfig(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return absl::NotFoundError(absl::StrCat("cannot open the server config ", path));
  std::ostringstream text;
  text << file.rdbuf();
  const json document = json::parse(text.str(), nullptr, false);
  if (document.is_discarded()) {
    return absl::InvalidArgumentError(absl::StrCat("the server config ", path, " is not JSON"));
  }
  const auto in_file = [&path](const absl::Status& status) {
    return absl::Status(status.code(), absl::StrCat(path, ": ", std::string(status.message())));
  };
  if (!document.is_object()) return in_file(absl::InvalidArgumentError("must be a JSON object"));
  const Fields top(document, "the config");
  if (absl::Status known = top.OnlyKnown({"suites", "truth"}); !known.ok()) return in_file(known);
  const std::filesystem::path base =
      std::filesystem::absolute(std::filesystem::path(path)).parent_path();
  ServerConfig config;
  if (!document.contains("suites") || !document.at("suites").is_array()) {
    return in_file(top.Error("suites", "must be an array"));
  }
  std::set<std::string> names;
  size_t index = 0;
  for (const json& item : document.at("suites")) {
    absl::StatusOr<SuiteConfig> suite = ParseSuite(item, index++, base);
    if (!suite.ok()) return in_file(suite.status());
    if (!names.insert(suite->name).second) {
      return in_file(absl::InvalidArgumentError(
          absl::StrCat("suite '", suite->name, "': field 'name' repeats another suite's")));
    }
    config.suites.push_back(*std::move(suite));
  }
  if (document.contains("truth")) {
    if (!document.at("truth").is_array()) return in_file(top.Error("truth", "must be an array"));
    std::set<std::string> truth_names;
    index = 0;
    for (const json& item : document.at("truth")) {
      absl::StatusOr<TruthSet> truth = ParseTruth(item, index++, base);
      if (!truth.ok()) return in_file(truth.status());
      if (!truth_names.insert(truth->name).second) {
        return in_file(absl::InvalidArgumentError(absl::StrCat(
            "truth set '", truth->name, "': field 'name' repeats another truth set's")));
      }
      config.truth_sets.push_back(*std::move(truth));
    }
  }
  return config;
}

std::string SuiteConfigToJson(const SuiteConfig& suite) {
  json subsets = json::array();
  for (const eval::SubsetKind kind : suite.subsets) subsets.push_back(eval::SubsetKindName(kind));
  json object = {
      {"name", suite.name},
      {"description", suite.description},
      {"task", homogenize::TaskName(suite.task)},
      {"horizon_steps", suite.horizon_steps},
      {"id", {{"name", suite.id.name}, {"cache", suite.id.cache_path}}},
      {"metric", absl::StrCat(suite.headline_scope, ".", suite.headline_metric)},
      {"order", suite.ascending ? "asc" : "desc"},
      {"metrics", suite.metrics},
      {"subsets", subsets},
      {"num_modes", suite.num_modes},
      {"seed", suite.seed},
      {"threads", suite.threads},
      {"deadline_ms", suite.deadline_ms},
      {"memory_limit_mb", suite.memory_limit_mb},
  };
  if (suite.has_ood()) {
    object["ood"] = {{"name", suite.ood.name}, {"cache", suite.ood.cache_path}};
  }
  return object.dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace trajbench::suites
