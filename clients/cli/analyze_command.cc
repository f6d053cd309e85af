#include "clients/cli/analyze_command.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "clients/cli/analyze_scenes.h"
#include "clients/cli/analyze_svg.h"
#include "clients/cli/progress_bar.h"
#include "datasets/analysis/empirical_bayes.h"
#include "datasets/analysis/information_criteria.h"
#include "datasets/analysis/posterior_fit_error.h"
#include "datasets/analysis/task_complexity.h"
#include "datasets/analysis/trajectory_extraction.h"
#include "datasets/analysis/type2_likelihood.h"

namespace trajbench::cli {
namespace {

struct AnalyzeRequest {
  std::string mode;
  std::vector<std::string> data;
  std::string analysis_class;  // empty: vehicle, or every class for outliers
  double duration = 5.0;
  int degree = 0;  // 0: the mode's default
  bool json = false;
  std::string svg;
  int epochs = 0;              // 0: thesis table
  double learning_rate = 0.0;  // 0: thesis table
  uint64_t seed = 1;
};

struct Extracted {
  analysis::Extraction extraction;
  scene::DatasetId dataset = scene::DatasetId::kArgoverse2;
};

absl::StatusOr<Extracted> Extract(const AnalyzeRequest& request, analysis::AnalysisClass cls) {
  Extracted result;
  analysis::ExtractionOptions options;
  options.analysis_class = cls;
  options.duration = request.duration;
  options.seed = request.seed;
  bool first = true;
  ProgressBar bar(
      absl::StrCat("analyze ", request.mode, " (", analysis::AnalysisClassName(cls), ")"), 0);
  const absl::Status status = ForEachRawScene(
      request.data,
      [&](const scene::RawScene& raw) {
        if (first) result.dataset = raw.dataset;
        first = false;
        return analysis::ExtractTrajectories(raw, options, result.extraction);
      },
      [&bar](int64_t done, int64_t total) {
        if (total > 0) bar.SetTotal(total);
        bar.Update(done);
      });
  bar.Finish();
  if (!status.ok()) return status;
  return result;
}

nlohmann::json CountsJson(const analysis::ExtractionCounts& c) {
  auto percent = [&c](int64_t n) {
    return c.candidates > 0 ? 100.0 * static_cast<double>(n) / static_cast<double>(c.candidates)
                            : 0.0;
  };
  const int64_t outliers = c.timing + c.static_tracks + c.rts_deviation + c.rts_acceleration;
  return {{"tracks", c.tracks},
          {"too_short", c.too_short},
          {"candidates", c.candidates},
          {"out_of_view", c.out_of_view},
          {"no_ego_pose", c.no_ego_pose},
          {"timing", c.timing},
          {"static", c.static_tracks},
          {"rts_deviation", c.rts_deviation},
          {"rts_acceleration", c.rts_acceleration},
          {"kept", c.kept},
          {"percent",
           {{"timing", percent(c.timing)},
            {"static", percent(c.static_tracks)},
            {"out_of_view", percent(c.out_of_view)},
            {"rts", percent(c.rts_deviation + c.rts_acceleration)},
            {"total", percent(outliers)},
            {"total_with_out_of_view", percent(outliers + c.out_of_view)}}}};
}

analysis::AdamOptions AdamFor(const AnalyzeRequest& request, scene::DatasetId dataset,
                              analysis::AnalysisClass cls) {
  analysis::AdamOptions options =
      analysis::ThesisAdamOptions(dataset, cls == analysis::AnalysisClass::kEgo);
  if (request.epochs > 0) options.epochs = request.epochs;
  if (request.learning_rate > 0) options.learning_rate = request.learning_rate;
  options.seed = request.seed;
  return options;
}

absl::StatusOr<std::vector<analysis::PreparedTrajectory>> PrepareAll(
    const std::vector<analysis::AnalysisTrajectory>& trajectories, int degree,
    analysis::NoiseModelKind kind) {
  std::vector<analysis::PreparedTrajectory> prepared;
  prepared.reserve(trajectories.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    absl::StatusOr<analysis::PreparedTrajectory> one =
        analysis::PrepareTrajectory(trajectories[i], degree, kind);
    if (!one.ok()) {
      return absl::Status(one.status().code(), absl::StrCat("trajectory ", i, ": ",
                                                            std::string(one.status().message())));
    }
    prepared.push_back(std::move(*one));
  }
  return prepared;
}

absl::StatusOr<analysis::EmpiricalBayesEstimate> Estimate(
    const AnalyzeRequest& request, const Extracted& extracted, analysis::AnalysisClass cls,
    int degree, std::vector<analysis::PreparedTrajectory>& prepared_out) {
  const analysis::NoiseModelKind kind = analysis::NoiseModelOf(cls);
  absl::StatusOr<std::vector<analysis::PreparedTrajectory>> prepared =
      PrepareAll(extracted.extraction.trajectories, degree, kind);
  if (!prepared.ok()) return prepared.status();
  const analysis::AdamOptions adam = AdamFor(request, extracted.dataset, cls);
  ProgressBar bar(absl::StrCat("empirical Bayes, degree ", degree), adam.epochs);
  absl::StatusOr<analysis::EmpiricalBayesEstimate> estimate = analysis::EstimateEmpiricalBayes(
      *prepared, degree, kind, adam, [&bar](int done, int) { bar.Update(done); });
  bar.Finish();
  prepared_out = std::move(*prepared);
  return estimate;
}

absl::Status WriteSvg(const std::string& path, const std::string& svg) {
  std::ofstream out(path);
  out << svg;
  out.close();
  if (!out) return absl::InternalError(absl::StrCat("cannot write ", path));
  return absl::OkStatus();
}

absl::StatusOr<nlohmann::json> RunNoise(const AnalyzeRequest& request,
                                        analysis::AnalysisClass cls) {
  absl::StatusOr<Extracted> extracted = Extract(request, cls);
  if (!extracted.ok()) return extracted.status();
  const int degree = request.degree > 0 ? request.degree : 5;
  if (extracted->extraction.trajectories.empty()) {
    return absl::FailedPreconditionError(absl::StrCat("no ", analysis::AnalysisClassName(cls),
                                                      " trajectories of ", request.duration,
                                                      " s survived extraction"));
  }
  std::vector<analysis::PreparedTrajectory> prepared;
  absl::StatusOr<analysis::EmpiricalBayesEstimate> estimate =
      Estimate(request, *extracted, cls, degree, prepared);
  if (!estimate.ok()) return estimate.status();
  const analysis::FitErrorSummary afe = analysis::PosteriorFitError(estimate->parameters, prepared);
  nlohmann::json out = {{"class", analysis::AnalysisClassName(cls)},
                        {"duration_s", request.duration},
                        {"degree", degree},
                        {"trajectories", estimate->trajectories},
                        {"log_likelihood", estimate->log_likelihood},
                        {"aic", analysis::Aic(*estimate)},
                        {"bic", analysis::Bic(*estimate)}};
  if (cls == analysis::AnalysisClass::kEgo) {
    const poly::EgoNoise ego = analysis::DecodeEgoNoise(estimate->parameters);
    out["ego"] = {{"sigma_diag", ego.sigma_diag}, {"sigma_cov", ego.sigma_cov}};
  } else {
    const poly::PolarNoise polar = analysis::DecodePolarNoise(estimate->parameters);
    out["non_ego"] = {{"sigma_psi", polar.sigma_psi},
                      {"b0", polar.b0},
                      {"b1", polar.b1},
                      {"b2", polar.b2},
                      {"sigma_c", polar.sigma_c},
                      {"sigma_r_at",
                       {{"10", std::sqrt(polar.RadialVariance(10))},
                        {"20", std::sqrt(polar.RadialVariance(20))},
                        {"40", std::sqrt(polar.RadialVariance(40))}}}};
  }
  const std::vector<double>& curve = estimate->epoch_mean_log_likelihood;
  if (!curve.empty()) {
    const std::size_t earlier = curve.size() > 10 ? curve.size() - 11 : 0;
    out["convergence"] = {{"epochs", curve.size()},
                          {"mean_ll_last_epoch", curve.back()},
                          {"mean_ll_10_epochs_before", curve[earlier]}};
  }
  out["afe"] = {
      {"mean", afe.mean}, {"lon", afe.longitudinal}, {"lat", afe.lateral}, {"p999", afe.p999}};
  out["outliers"] = CountsJson(extracted->extraction.counts);
  return out;
}

absl::StatusOr<nlohmann::json> RunDegree(const AnalyzeRequest& request,
                                         analysis::AnalysisClass cls) {
  absl::StatusOr<Extracted> extracted = Extract(request, cls);
  if (!extracted.ok()) return extracted.status();
  if (extracted->extraction.trajectories.empty()) {
    return absl::FailedPreconditionError("no trajectories survived extraction");
  }
  const int max_degree = request.degree > 0 ? request.degree : 8;
  nlohmann::json aic = nlohmann::json::object();
  nlohmann::json bic = nlohmann::json::object();
  // Mean log-likelihood per trajectory gained over the last 10 epochs, per degree (convergence).
  nlohmann::json gain = nlohmann::json::object();
  std::optional<std::pair<int, double>> best_aic;
  std::optional<std::pair<int, double>> best_bic;
  PlotSeries aic_series{"AIC", {}};
  PlotSeries bic_series{"BIC", {}};
  const int samples = static_cast<int>(extracted->extraction.trajectories.front().times.size());
  for (int degree = 1; degree <= max_degree && degree < samples; ++degree) {
    std::vector<analysis::PreparedTrajectory> prepared;
    absl::StatusOr<analysis::EmpiricalBayesEstimate> estimate =
        Estimate(request, *extracted, cls, degree, prepared);
    if (!estimate.ok()) return estimate.status();
    const double a = analysis::Aic(*estimate);
    const double b = analysis::Bic(*estimate);
    aic[std::to_string(degree)] = a;
    bic[std::to_string(degree)] = b;
    const std::vector<double>& curve = estimate->epoch_mean_log_likelihood;
    if (!curve.empty()) {
      gain[std::to_string(degree)] =
          curve.back() - curve[curve.size() > 10 ? curve.size() - 11 : 0];
    }
    aic_series.points.emplace_back(degree, a);
    bic_series.points.emplace_back(degree, b);
    if (!best_aic || a > best_aic->second) best_aic = {degree, a};
    if (!best_bic || b > best_bic->second) best_bic = {degree, b};
  }
  if (!request.svg.empty()) {
    const absl::Status written =
        WriteSvg(request.svg,
                 LinePlotSvg(absl::StrFormat("%s, T' = %g s: AIC / BIC vs degree (maximised)",
                                             analysis::AnalysisClassName(cls), request.duration),
                             "polynomial degree N", "criterion", {aic_series, bic_series}));
    if (!written.ok()) return written;
  }
  return nlohmann::json{{"class", analysis::AnalysisClassName(cls)},
                        {"duration_s", request.duration},
                        {"trajectories", extracted->extraction.trajectories.size()},
                        {"aic", aic},
                        {"bic", bic},
                        {"mean_ll_gain_last_10_epochs", gain},
                        {"best_aic", best_aic ? best_aic->first : 0},
                        {"best_bic", best_bic ? best_bic->first : 0}};
}

absl::StatusOr<nlohmann::json> RunOutliers(const AnalyzeRequest& request,
                                           const std::vector<analysis::AnalysisClass>& classes) {
  nlohmann::json out = {{"duration_s", request.duration}};
  for (const analysis::AnalysisClass cls : classes) {
    absl::StatusOr<Extracted> extracted = Extract(request, cls);
    if (!extracted.ok()) return extracted.status();
    out[analysis::AnalysisClassName(cls)] = CountsJson(extracted->extraction.counts);
  }
  return out;
}

absl::StatusOr<nlohmann::json> RunComplexity(const AnalyzeRequest& request) {
  analysis::ComplexitySummary summary;
  analysis::ComplexityOptions options;
  ProgressBar bar("analyze complexity", 0);
  const absl::Status status = ForEachRawScene(
      request.data,
      [&](const scene::RawScene& raw) {
        return analysis::AddTaskComplexity(raw, options, summary);
      },
      [&bar](int64_t done, int64_t total) {
        if (total > 0) bar.SetTotal(total);
        bar.Update(done);
      });
  bar.Finish();
  if (!status.ok()) return status;
  std::vector<double> lon;
  std::vector<double> lat;
  std::map<std::string, int64_t> buckets = {{"easy", 0}, {"medium", 0}, {"hard", 0}};
  for (const analysis::AgentComplexity& agent : summary.agents) {
    lon.push_back(agent.normalized_deviation.x());
    lat.push_back(agent.normalized_deviation.y());
    ++buckets[analysis::DifficultyName(agent.difficulty)];
  }
  auto percentiles = [](const std::vector<double>& values) {
    nlohmann::json p = nlohmann::json::object();
    for (const int q : {5, 25, 50, 75, 95}) {
      p[absl::StrCat("p", q)] = analysis::Percentile(values, q / 100.0);
    }
    return p;
  };
  if (!request.svg.empty()) {
    constexpr int kBins = 60;
    constexpr double kLow = -1.0;
    constexpr double kHigh = 2.0;
    auto density = [&](const std::vector<double>& values, const std::string& name) {
      std::vector<double> counts(kBins, 0.0);
      const double width = (kHigh - kLow) / kBins;
      for (const double v : values) {
        const int bin = static_cast<int>(std::floor((v - kLow) / width));
        if (bin >= 0 && bin < kBins) counts[bin] += 1.0;
      }
      PlotSeries series{name, {}};
      for (int i = 0; i < kBins; ++i) {
        const double norm = values.empty() ? 0.0 : counts[i] / (values.size() * width);
        series.points.emplace_back(kLow + (i + 0.5) * width, norm);
      }
      return series;
    };
    const absl::Status written = WriteSvg(
        request.svg,
        LinePlotSvg(absl::StrFormat("normalised deviation from constant velocity, H = %g s",
                                    options.horizon),
                    "d (1 = constant velocity for lon, 0 for lat)", "density",
                    {density(lon, "longitudinal d_x"), density(lat, "lateral d_y")}));
    if (!written.ok()) return written;
  }
  return nlohmann::json{{"horizon_s", options.horizon},
                        {"agents", summary.agents.size()},
                        {"skipped_slow", summary.skipped_slow},
                        {"skipped_unobserved", summary.skipped_unobserved},
                        {"lon", percentiles(lon)},
                        {"lat", percentiles(lat)},
                        {"kalman_horizon_s", options.kalman_horizon},
                        {"kalman_difficulty", buckets},
                        {"kalman_thresholds_m",
                         {{"easy_max", options.easy_max}, {"medium_max", options.medium_max}}}};
}

void PrintTable(const nlohmann::json& result) {
  for (const auto& [key, value] : result.items()) {
    if (value.is_object()) {
      std::cout << key << ":\n";
      for (const auto& [inner_key, inner_value] : value.items()) {
        std::cout << "  " << inner_key << ": " << inner_value.dump() << "\n";
      }
    } else {
      std::cout << key << ": " << value.dump() << "\n";
    }
  }
}

int RunAnalyze(const AnalyzeRequest& request) {
  std::vector<analysis::AnalysisClass> classes;
  if (!request.analysis_class.empty() || request.mode != "outliers") {
    absl::StatusOr<analysis::AnalysisClass> cls = analysis::ParseAnalysisClass(
        request.analysis_class.empty() ? "vehicle" : request.analysis_class);
    if (!cls.ok()) {
      std::cerr << "trajbench analyze: " << cls.status().message() << "\n";
      return 2;
    }
    classes.push_back(*cls);
  } else {
    classes = {analysis::AnalysisClass::kEgo, analysis::AnalysisClass::kVehicle,
               analysis::AnalysisClass::kCyclist, analysis::AnalysisClass::kPedestrian};
  }
  absl::StatusOr<nlohmann::json> result = absl::InternalError("unknown mode");
  if (request.mode == "noise") {
    result = RunNoise(request, classes.front());
  } else if (request.mode == "degree") {
    result = RunDegree(request, classes.front());
  } else if (request.mode == "outliers") {
    result = RunOutliers(request, classes);
  } else {
    result = RunComplexity(request);
  }
  if (!result.ok()) {
    std::cerr << "trajbench analyze " << request.mode << ": " << result.status().message() << "\n";
    return 1;
  }
  if (request.json) {
    std::cout << result->dump() << "\n";
  } else {
    PrintTable(*result);
  }
  return 0;
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<AnalyzeRequest>();
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "Dataset analysis: empirical Bayes noise / prior, AIC / BIC degree, outliers, complexity");
  analyze->add_option("mode", request->mode, "noise | degree | outliers | complexity")
      ->required()
      ->check(CLI::IsMember({"noise", "degree", "outliers", "complexity"}));
  analyze->add_option("--data", request->data, "Raw A2 scenario dirs / WO shards or their roots")
      ->required();
  analyze->add_option("--class", request->analysis_class,
                      "ego | vehicle | cyclist | pedestrian (default vehicle; outliers: all)");
  analyze->add_option("--duration", request->duration, "Trajectory duration T' [s]")
      ->default_val(5.0)
      ->check(CLI::Range(1.0, 9.0));
  analyze
      ->add_option("--degree", request->degree,
                   "noise: the degree (default 5); degree: the largest degree (default 8)")
      ->check(CLI::Range(1, 20));
  analyze->add_flag("--json", request->json, "Print JSON");
  analyze->add_option("--svg", request->svg, "degree / complexity: write an SVG plot here");
  analyze->add_option("--epochs", request->epochs, "Adam epochs (default: thesis table)")
      ->check(CLI::Range(1, 100000));
  analyze->add_option("--lr", request->learning_rate, "Adam learning rate (default: thesis)")
      ->check(CLI::PositiveNumber);
  analyze->add_option("--seed", request->seed, "Segment choice and mini-batch seed")
      ->default_val(1);
  analyze->callback([request, &exit_code] { exit_code = RunAnalyze(*request); });
}

}  // namespace trajbench::cli
