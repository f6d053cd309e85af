// Counts over many homogenized scenes: scenes in and out, drops by reason and the summed mapping
// decisions. Not thread-safe; give each thread its own report and Merge them.
#ifndef TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_REPORT_H_
#define TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_REPORT_H_

#include <cstdint>
#include <map>
#include <string>

#include "datasets/homogenize/homogenize_outcome.h"

namespace trajbench::homogenize {

struct HomogenizeReport {
  int64_t scenes_in = 0;
  int64_t scenes_out = 0;
  std::map<std::string, int64_t> dropped;    // drop reason -> scenes
  std::map<std::string, int64_t> decisions;  // decision -> summed count

  // One more scene: scenes_in + 1, and scenes_out + 1 or dropped[drop_reason] + 1; decisions
  // summed in either case.
  void Add(const HomogenizeOutcome& outcome);
  // Adds every count of `other`.
  void Merge(const HomogenizeReport& other);
};

}  // namespace trajbench::homogenize

#endif  // TRAJBENCH_DATASETS_HOMOGENIZE_HOMOGENIZE_REPORT_H_
