#include "server/rpc/leaderboard_message.h"

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/eval/eval_options.h"
#include "server/rpc/proto_enums.h"
#include "server/rpc/request_validation.h"

namespace trajbench::rpc {
namespace {

// The suite's metric column names: every metric, then every other subset's prefixed ones.
std::vector<std::string> ColumnNames(const suites::SuiteConfig& suite) {
  std::vector<std::string> names = suite.metrics;
  for (const eval::SubsetKind subset : suite.subsets) {
    if (subset == eval::SubsetKind::kAll) continue;
    for (const std::string& metric : suite.metrics) {
      names.push_back(absl::StrCat(eval::SubsetKindName(subset), ".", metric));
    }
  }
  return names;
}

struct Ranking {
  std::string scope;
  std::string metric;
};

absl::StatusOr<Ranking> ParseRanking(const suites::SuiteConfig& suite, const std::string& text) {
  if (text.empty()) return Ranking{suite.headline_scope, suite.headline_metric};
  const size_t dot = text.find('.');
  if (dot == std::string::npos) {
    return absl::InvalidArgumentError(
        absl::StrCat("metric: '", text, "' is not '<id|ood|delta|delta_percent>.<metric>'"));
  }
  Ranking ranking{text.substr(0, dot), text.substr(dot + 1)};
  if (ranking.scope != "id" && ranking.scope != "ood" && ranking.scope != "delta" &&
      ranking.scope != "delta_percent") {
    return absl::InvalidArgumentError(
        absl::StrCat("metric: scope '", ranking.scope, "' of '", text,
                     "' is unknown, 'id', 'ood', 'delta' or 'delta_percent' expected"));
  }
  if (!suite.has_ood() && ranking.scope != "id") {
    return absl::InvalidArgumentError(absl::StrCat("metric: suite ", suite.name,
                                                   " has no OoD split, so no '", ranking.scope,
                                                   "' values; rank by id.<metric>"));
  }
  const std::vector<std::string> columns = ColumnNames(suite);
  if (std::find(columns.begin(), columns.end(), ranking.metric) == columns.end()) {
    return absl::InvalidArgumentError(
        absl::StrCat("metric: suite ", suite.name, " has no metric '", ranking.metric, "'"));
  }
  return ranking;
}

void FillValue(const store::MetricRow& row, const std::string& name,
               trajbench::v1::MetricValue& out) {
  out.set_name(name);
  out.set_value(row.value);
  if (row.ci_low.has_value() && row.ci_high.has_value()) {
    out.set_has_interval(true);
    out.set_ci_low(*row.ci_low);
    out.set_ci_high(*row.ci_high);
  }
}

void FillRow(const store::LeaderboardEntry& entry, const std::vector<std::string>& columns,
             int32_t rank, trajbench::v1::LeaderboardRow& row) {
  row.set_rank(rank);
  row.set_submission_id(entry.submission.id);
  row.set_name(entry.submission.name);
  row.set_version(entry.submission.version);
  row.set_user(entry.submission.user);
  row.set_trained_on(entry.submission.trained_on);
  row.set_kind(ToProtoKind(entry.submission.kind));
  row.set_parameter_count(entry.submission.parameter_count);
  row.set_predict_ms_p50(entry.predict_ms_p50);
  row.set_predict_ms_p95(entry.predict_ms_p95);
  row.set_finished_unix_ms(entry.submission.finished_unix_ms);
  row.set_ranked_value(entry.ranked_value);
  std::map<std::pair<std::string, std::string>, const store::MetricRow*> rows;
  for (const store::MetricRow& metric : entry.metrics)
    rows[{metric.scope, metric.metric}] = &metric;
  const auto find = [&](const char* scope, const std::string& metric) -> const store::MetricRow* {
    const auto it = rows.find({scope, metric});
    return it == rows.end() ? nullptr : it->second;
  };
  for (const std::string& column : columns) {
    trajbench::v1::LeaderboardCell* cell = row.add_cells();
    cell->set_metric(column);
    const store::MetricRow* id = find("id", column);
    const store::MetricRow* ood = find("ood", column);
    const store::MetricRow* delta = find("delta", column);
    const store::MetricRow* percent = find("delta_percent", column);
    // A value the submission does not have (no OoD split in an ID-only suite) is NaN, not 0.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const auto& [row, out] : {std::pair{id, cell->mutable_id()}, {ood, cell->mutable_ood()}}) {
      if (row != nullptr) {
        FillValue(*row, column, *out);
      } else {
        out->set_name(column);
        out->set_value(nan);
      }
    }
    cell->set_delta(delta != nullptr ? delta->value : nan);
    cell->set_delta_percent(percent != nullptr ? percent->value : nan);
  }
}

}  // namespace

absl::StatusOr<trajbench::v1::Leaderboard> BuildLeaderboard(
    store::Store& store, const suites::SuiteConfig& suite,
    const trajbench::v1::GetLeaderboardRequest& request) {
  TRAJBENCH_ASSIGN_OR_RETURN(const Ranking ranking, ParseRanking(suite, request.metric()));
  store::LeaderboardQuery query;
  query.suite = suite.name;
  query.scope = ranking.scope;
  query.metric = ranking.metric;
  query.ascending = request.order().empty() ? suite.ascending : request.order() == "asc";
  query.limit = EffectivePageLimit(request.limit());
  query.offset = request.offset();
  TRAJBENCH_ASSIGN_OR_RETURN(const store::LeaderboardPage page, store.Leaderboard(query));
  trajbench::v1::Leaderboard board;
  board.set_suite(suite.name);
  board.set_metric(absl::StrCat(ranking.scope, ".", ranking.metric));
  board.set_order(query.ascending ? "asc" : "desc");
  board.set_total(page.total);
  board.set_ood_split(suite.has_ood() ? suite.ood.name : "");
  const std::vector<std::string> columns = ColumnNames(suite);
  int32_t rank = query.offset + 1;
  for (const store::LeaderboardEntry& entry : page.entries) {
    FillRow(entry, columns, rank++, *board.add_rows());
  }
  return board;
}

}  // namespace trajbench::rpc
