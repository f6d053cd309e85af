// The `leaderboard` command's renderings of a Leaderboard reply.
//
// Columns, in every format: rank, model ("name version"), user, trained on, then for each suite
// metric (the rows' cells, in the suite's order) ID, OoD, Delta (OoD - ID) and Delta % (ID alone
// for an ID-only suite: empty ood_split), then params and the inference time p50 / p95 in ms. The
// Markdown table adds the 95 % intervals of ID and OoD as "[lo, hi]". The JSON document:
//   {"suite", "metric" (the ranking metric "<split>.<metric>"), "order" ("asc" | "desc"),
//    "total" (finished submissions of the suite), "ood_split" ("" for an ID-only suite;
//    its ood values are null), "rows": [{
//      "rank", "submission_id", "name", "version", "user", "trained_on",
//      "kind" ("plugin" | "remote"), "parameter_count", "predict_ms_p50", "predict_ms_p95",
//      "finished_unix_ms", "ranked_value",
//      "metrics": {"<metric>": {"id", "id_ci95" ([lo, hi] or null), "ood", "ood_ci95",
//                               "delta", "delta_percent"}}}]}
// Values that are not finite (delta_percent when ID is 0) are null in JSON and "-" in tables.
#ifndef TRAJBENCH_CLIENTS_CLI_LEADERBOARD_RENDER_H_
#define TRAJBENCH_CLIENTS_CLI_LEADERBOARD_RENDER_H_

#include <nlohmann/json.hpp>
#include <string>

#include "trajbench/v1/results.pb.h"

namespace trajbench::cli {

std::string LeaderboardToTable(const v1::Leaderboard& board);
std::string LeaderboardToMarkdown(const v1::Leaderboard& board);
nlohmann::ordered_json LeaderboardToJson(const v1::Leaderboard& board);

// "plugin", "remote" or "unspecified".
std::string SubmissionKindName(v1::SubmissionKind kind);
// A finite value as a JSON number, anything else as null.
nlohmann::ordered_json JsonNumber(double value);

}  // namespace trajbench::cli

#endif  // TRAJBENCH_CLIENTS_CLI_LEADERBOARD_RENDER_H_
