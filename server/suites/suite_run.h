// RunSuite: one predictor through every split of a suite — ID then OoD (an ID-only suite has no
// OoD runs and no deltas), each subset of the suite — with the options of a local `trajbench eval`
// (eval_options.h defaults, the suite's horizon, modes and seed, failure policy kCountFailed), and
// the runs turned into store rows: a SplitSummary per (scope, subset), MetricRow values with their
// intervals per scope, the deltas (ood - id, and percent) of every metric both scopes have, the ID
// split's per-scene rows (subset all), and the inference-time percentiles over every call.
//
// The same function serves plugin submissions (a sandboxed plugin_host predictor) and remote
// evaluations (a predictor that forwards to the client), so both give the numbers `trajbench
// eval` gives for the same model. `progress` gets the scenes done / failed over every split and
// their total (known up front: the subsets' sizes), and the split being run ("id", "ood.r20p").
#ifndef TRAJBENCH_SERVER_SUITES_SUITE_RUN_H_
#define TRAJBENCH_SERVER_SUITES_SUITE_RUN_H_

#include <cstdint>
#include <functional>
#include <string>

#include "absl/status/statusor.h"
#include "server/predictor/predictor.h"
#include "server/store/store.h"
#include "server/suites/suite_config.h"

namespace trajbench::suites {

using SuiteProgress =
    std::function<void(const std::string& split, int64_t done, int64_t failed, int64_t total)>;

struct SuiteRunOptions {
  int threads = 0;  // 0: the suite's
  SuiteProgress progress;
};

absl::StatusOr<store::SubmissionResults> RunSuite(const SuiteConfig& suite,
                                                  predictor::Predictor& predictor,
                                                  const SuiteRunOptions& options);

}  // namespace trajbench::suites

#endif  // TRAJBENCH_SERVER_SUITES_SUITE_RUN_H_
