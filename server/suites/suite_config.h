// The server's configuration file: the suites a leaderboard ranks and the truth sets official
// submission files are scored against.
//
// JSON, paths relative to the file's directory:
// {
//   "suites": [{
//     "name": "a2-to-wo-marginal", "description": "...",
//     "task": "marginal", "horizon_steps": 41,
//     "id":  {"name": "a2-val", "cache": "a2_val_marginal.cache"},
//     "ood": {"name": "wo-val", "cache": "wo_val_marginal.cache"},   optional (an ID-only suite
//                                              ranks by "id.<metric>" and has no deltas)
//     "metric": "ood.minFDE6", "order": "asc",
//     "metrics": ["minADE6", "minFDE6", "MR6"],
//     "subsets": ["all"],                      optional, default ["all"]
//     "num_modes": 6,                          optional: 6 (marginal, joint), 32 (sim agents)
//     "seed": 0, "threads": 2, "deadline_ms": 2000, "memory_limit_mb": 4096   optional
//   }],
//   "truth": [{"name": "wo-val", "dataset": "wo", "paths": ["wo/val"]}]   optional
// }
// LoadServerConfig checks every field (known task, subset and order names, horizon >= 1, unique
// suite and truth names, the headline metric "<id|ood|delta>.<metric>" with the metric among
// `metrics` or a subset-prefixed one, caches that exist and whose task matches) and names the
// suite and the field in its InvalidArgument.
#ifndef TRAJBENCH_SERVER_SUITES_SUITE_CONFIG_H_
#define TRAJBENCH_SERVER_SUITES_SUITE_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "datasets/homogenize/task.h"
#include "server/eval/eval_options.h"

namespace trajbench::suites {

struct SuiteSplit {
  std::string name;        // e.g. "a2-val"
  std::string cache_path;  // absolute, or relative to the working directory
};

struct SuiteConfig {
  std::string name;
  std::string description;
  homogenize::Task task = homogenize::Task::kMarginal;
  int horizon_steps = 0;
  SuiteSplit id;
  SuiteSplit ood;  // empty in an ID-only suite
  bool has_ood() const { return !ood.cache_path.empty(); }
  std::string headline_scope = "ood";  // "id", "ood" or "delta"
  std::string headline_metric;         // e.g. "minFDE6"
  bool ascending = true;
  std::vector<std::string> metrics;
  std::vector<eval::SubsetKind> subsets = {eval::SubsetKind::kAll};
  int num_modes = 6;
  uint64_t seed = 0;
  int threads = 2;
  int deadline_ms = 2000;
  int64_t memory_limit_mb = 4096;
};

struct TruthSet {
  std::string name;                // e.g. "wo-val"
  std::string dataset;             // "wo" or "a2"
  std::vector<std::string> paths;  // WO shards / directories, or A2 scenario directories
};

struct ServerConfig {
  std::vector<SuiteConfig> suites;
  std::vector<TruthSet> truth_sets;

  const SuiteConfig* FindSuite(const std::string& name) const;
  const TruthSet* FindTruth(const std::string& name) const;
};

absl::StatusOr<ServerConfig> LoadServerConfig(const std::string& path);
// The suite as the configuration file spells it (stored with the suite in the database).
std::string SuiteConfigToJson(const SuiteConfig& suite);

}  // namespace trajbench::suites

#endif  // TRAJBENCH_SERVER_SUITES_SUITE_CONFIG_H_
