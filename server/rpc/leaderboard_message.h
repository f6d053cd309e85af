// GetLeaderboard's answer for one suite: the ranking metric "<scope>.<metric>" (split at the first
// '.'; scope id, ood, delta or delta_percent; the metric one of the suite's metrics, or
// "<subset>.<metric>" for another of its subsets; empty: the suite's headline) and the order
// ("asc" / "desc"; empty: the suite's). A row per finished submission, best first, with one cell
// per suite metric (the "all" subset first, then every other subset's, prefixed), each with the
// ID and OoD values and intervals and the delta (ood - id) and delta percent.
//
// InvalidArgument naming "metric" for a ranking metric the suite does not have.
#ifndef TRAJBENCH_SERVER_RPC_LEADERBOARD_MESSAGE_H_
#define TRAJBENCH_SERVER_RPC_LEADERBOARD_MESSAGE_H_

#include "absl/status/statusor.h"
#include "server/store/store.h"
#include "server/suites/suite_config.h"
#include "trajbench/v1/results.pb.h"
#include "trajbench/v1/service.pb.h"

namespace trajbench::rpc {

// `request` was validated by ValidateGetLeaderboard and names `suite`.
absl::StatusOr<trajbench::v1::Leaderboard> BuildLeaderboard(
    store::Store& store, const suites::SuiteConfig& suite,
    const trajbench::v1::GetLeaderboardRequest& request);

}  // namespace trajbench::rpc

#endif  // TRAJBENCH_SERVER_RPC_LEADERBOARD_MESSAGE_H_
