#include "datasets/argoverse2/a2_submission.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <utility>

#include "absl/strings/str_cat.h"
#include "datasets/argoverse2/parquet_writer.h"
#include "datasets/scene/status_macros.h"

namespace trajbench::argoverse2 {
namespace {

constexpr double kWorldProbabilityTolerance = 1e-6;
constexpr double kProbabilitySumTolerance = 1e-3;

// The double values of one LIST<DOUBLE | FLOAT> column, one span of slots per row.
struct ListColumn {
  const ParquetColumn* column = nullptr;
  const std::vector<double>* doubles = nullptr;
  const std::vector<float>* floats = nullptr;

  int64_t size(int64_t row) const {
    return column->list_offsets[row + 1] - column->list_offsets[row];
  }
  double at(int64_t row, int64_t i) const {
    const size_t slot = static_cast<size_t>(column->list_offsets[row] + i);
    return doubles != nullptr ? (*doubles)[slot] : static_cast<double>((*floats)[slot]);
  }
  bool null_at(int64_t row, int64_t i) const {
    return column->is_null[static_cast<size_t>(column->list_offsets[row] + i)];
  }
};

absl::StatusOr<ListColumn> FindListColumn(const ParquetTable& table, const std::string& name) {
  const ParquetColumn* column = table.Find(name);
  if (column == nullptr) {
    return absl::InvalidArgumentError(
        absl::StrCat(table.source, ": A2 submission has no column ", name));
  }
  ListColumn list;
  list.column = column;
  list.doubles = std::get_if<std::vector<double>>(&column->values);
  list.floats = std::get_if<std::vector<float>>(&column->values);
  if (!column->is_list || (list.doubles == nullptr && list.floats == nullptr)) {
    return absl::InvalidArgumentError(absl::StrCat(table.source, ": A2 submission column ", name,
                                                   " is not a list of double or float"));
  }
  return list;
}

// Per-row context for messages.
std::string RowLabel(const ParquetTable& table, int64_t row, const std::string& scenario,
                     const std::string& track) {
  return absl::StrCat(table.source, " row ", row, " (scenario ", scenario, ", track ", track, ")");
}

}  // namespace

absl::StatusOr<A2Submission> A2SubmissionFromTable(const ParquetTable& table, int num_steps) {
  TRAJBENCH_ASSIGN_OR_RETURN(auto scenario_ids, StringColumn(table, "scenario_id"));
  TRAJBENCH_ASSIGN_OR_RETURN(auto track_ids, StringColumn(table, "track_id"));
  TRAJBENCH_ASSIGN_OR_RETURN(auto probabilities, DoubleColumn(table, "probability"));
  TRAJBENCH_ASSIGN_OR_RETURN(ListColumn xs, FindListColumn(table, "predicted_trajectory_x"));
  TRAJBENCH_ASSIGN_OR_RETURN(ListColumn ys, FindListColumn(table, "predicted_trajectory_y"));

  A2Submission submission;
  std::unordered_map<std::string, size_t> scenario_index;
  // Per scenario: the track index of each track id, and the track last appended to.
  std::vector<std::unordered_map<std::string, size_t>> track_index;
  std::vector<size_t> current_track;
  for (int64_t row = 0; row < table.num_rows; ++row) {
    const std::string scenario = scenario_ids[row].value_or("");
    const std::string track = track_ids[row].value_or("");
    const std::string where = RowLabel(table, row, scenario, track);
    if (!scenario_ids[row] || !track_ids[row] || !probabilities[row] ||
        xs.column->row_is_null[row] || ys.column->row_is_null[row]) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": a value is null"));
    }
    const double probability = *probabilities[row];
    if (!std::isfinite(probability) || probability < 0.0 || probability > 1.0) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": probability ", probability, " is not in [0, 1]"));
    }
    if (xs.size(row) != num_steps || ys.size(row) != num_steps) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": predicted trajectory has ",
                                                     xs.size(row), " x and ", ys.size(row),
                                                     " y values, expected ", num_steps));
    }
    std::vector<double> x(num_steps), y(num_steps);
    for (int i = 0; i < num_steps; ++i) {
      if (xs.null_at(row, i) || ys.null_at(row, i)) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": position ", i, " is null"));
      }
      x[i] = xs.at(row, i);
      y[i] = ys.at(row, i);
      if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
        return absl::InvalidArgumentError(
            absl::StrCat(where, ": position ", i, " = (", x[i], ", ", y[i], ") is not finite"));
      }
    }

    auto [s_it, new_scenario] = scenario_index.try_emplace(scenario, submission.scenarios.size());
    if (new_scenario) {
      submission.scenarios.push_back(A2ScenarioForecast{scenario, {}, {}});
      track_index.emplace_back();
      current_track.push_back(0);
    }
    const size_t s = s_it->second;
    A2ScenarioForecast& forecast = submission.scenarios[s];
    auto [t_it, new_track] = track_index[s].try_emplace(track, forecast.tracks.size());
    if (new_track) {
      forecast.tracks.push_back(A2TrackForecast{track, {}, {}});
    } else if (t_it->second != current_track[s]) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": the track's rows are not contiguous in its scenario"));
    }
    current_track[s] = t_it->second;
    A2TrackForecast& track_forecast = forecast.tracks[t_it->second];
    const size_t world = track_forecast.x.size();
    if (t_it->second == 0) {
      forecast.probabilities.push_back(probability);
    } else if (world >= forecast.probabilities.size()) {
      return absl::InvalidArgumentError(absl::StrCat(where, ": world ", world, " exceeds the ",
                                                     forecast.probabilities.size(),
                                                     " worlds of the scenario's first track"));
    } else if (std::abs(forecast.probabilities[world] - probability) > kWorldProbabilityTolerance) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": probability ", probability, " of world ", world,
                       " differs from the first track's ", forecast.probabilities[world]));
    }
    track_forecast.x.push_back(std::move(x));
    track_forecast.y.push_back(std::move(y));
  }

  for (const A2ScenarioForecast& forecast : submission.scenarios) {
    const std::string where = absl::StrCat(table.source, " scenario ", forecast.scenario_id);
    for (const A2TrackForecast& track : forecast.tracks) {
      if (track.x.size() != forecast.probabilities.size()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": track ", track.track_id, " has ",
                                                       track.x.size(), " worlds, the first track ",
                                                       forecast.probabilities.size()));
      }
    }
    double sum = 0.0;
    for (double p : forecast.probabilities) sum += p;
    if (std::abs(sum - 1.0) > kProbabilitySumTolerance) {
      return absl::InvalidArgumentError(
          absl::StrCat(where, ": world probabilities sum to ", sum, ", not 1"));
    }
  }
  return submission;
}

absl::StatusOr<A2Submission> ReadA2Submission(const std::string& path, int num_steps) {
  TRAJBENCH_ASSIGN_OR_RETURN(ParquetTable table, ReadParquetFile(path));
  return A2SubmissionFromTable(table, num_steps);
}

ParquetTable A2SubmissionToTable(const A2Submission& submission) {
  std::vector<std::optional<std::string>> scenario_ids, track_ids;
  std::vector<std::optional<double>> probabilities;
  std::vector<std::vector<double>> xs, ys;
  for (const A2ScenarioForecast& forecast : submission.scenarios) {
    for (const A2TrackForecast& track : forecast.tracks) {
      for (size_t world = 0; world < track.x.size(); ++world) {
        scenario_ids.emplace_back(forecast.scenario_id);
        track_ids.emplace_back(track.track_id);
        probabilities.emplace_back(
            world < forecast.probabilities.size() ? forecast.probabilities[world] : 0.0);
        xs.push_back(track.x[world]);
        ys.push_back(track.y[world]);
      }
    }
  }
  ParquetTable table;
  table.source = "A2 submission";
  table.num_rows = static_cast<int64_t>(scenario_ids.size());
  table.columns.push_back(MakeStringColumn("scenario_id", std::move(scenario_ids), true));
  table.columns.push_back(MakeStringColumn("track_id", std::move(track_ids), true));
  table.columns.push_back(MakeDoubleColumn("probability", std::move(probabilities), true));
  table.columns.push_back(MakeDoubleListColumn("predicted_trajectory_x", std::move(xs)));
  table.columns.push_back(MakeDoubleListColumn("predicted_trajectory_y", std::move(ys)));
  return table;
}

absl::Status WriteA2Submission(const A2Submission& submission, const std::string& path) {
  return WriteParquetFile(A2SubmissionToTable(submission), path);
}

}  // namespace trajbench::argoverse2
