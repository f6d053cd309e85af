#include "datasets/homogenize/homogenize_report.h"

namespace trajbench::homogenize {

void HomogenizeReport::Add(const HomogenizeOutcome& outcome) {
  ++scenes_in;
  if (outcome.scene.has_value()) {
    ++scenes_out;
  } else {
    ++dropped[outcome.drop_reason];
  }
  for (const auto& [decision, count] : outcome.decisions) decisions[decision] += count;
}

void HomogenizeReport::Merge(const HomogenizeReport& other) {
  scenes_in += other.scenes_in;
  scenes_out += other.scenes_out;
  for (const auto& [reason, count] : other.dropped) dropped[reason] += count;
  for (const auto& [decision, count] : other.decisions) decisions[decision] += count;
}

}  // namespace trajbench::homogenize
