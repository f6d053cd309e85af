#include "clients/cli/eval_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/time/time.h"
#include "clients/cli/progress_bar.h"
#include "datasets/homogenize/task.h"
#include "server/eval/evaluator.h"
#include "server/plugin_host/plugin_host.h"

namespace trajbench::cli {
namespace {

// The progress label of a cache: "eval" and the file name without its extension.
std::string ProgressLabel(const std::string& cache_path) {
  return absl::StrCat("eval ", std::filesystem::path(cache_path).stem().string());
}

// `options` reporting to a progress bar for `cache_path`, which the caller keeps alive.
eval::EvalOptions WithProgress(eval::EvalOptions options, ProgressBar* bar) {
  options.progress = [bar](int64_t done, int64_t failed, int64_t total) {
    bar->SetTotal(total);
    bar->Update(done, failed);
  };
  return options;
}

// How the plugin was opened, with the host limits the request asked for.
PluginSource SourceOf(const EvalRequest& request) {
  return PluginSource{request.plugin, request.plugin_config,
                      SandboxLimits{request.isolation, request.deadline_ms, request.memory_limit_mb,
                                    request.max_restarts}};
}

// Reports a run that stopped with `status` on `err` and, with --format junit, writes a JUnit
// document holding the error to --out or `out`; returns kEvalExitFailed.
int FailedRun(const EvalRequest& request, const absl::Status& status, std::ostream& out,
              std::ostream& err) {
  const std::string message(status.message());
  err << "trajbench eval: " << message << "\n";
  if (request.format != "junit") return kEvalExitFailed;
  const std::string junit = RenderJunitError(message);
  if (request.out.empty()) {
    out << junit;
  } else if (absl::Status written = WriteFileAtomically(request.out, junit); !written.ok()) {
    err << "trajbench eval: " << written.message() << "\n";
  }
  return kEvalExitFailed;
}

// The report in the requested format and the threshold outcomes.
struct Report {
  std::string text;
  std::string per_scene;
  bool crossed = false;
};

Report SingleReport(const EvalRequest& request, const EvalPlan& plan,
                    const eval::EvalResult& result) {
  const std::vector<FailIfOutcome> outcomes = CheckFailIf(plan.fail_if, result);
  const std::vector<LabelledResult> labelled = {{"", &result}};
  Report report;
  if (request.format == "markdown") {
    report.text = EvalReportToMarkdown(result);
  } else if (request.format == "junit") {
    report.text = RenderJunit(outcomes, labelled);
  } else {
    report.text = DumpJson(EvalReportToJson(result, SourceOf(request)), 2) + "\n";
  }
  report.per_scene = PerSceneJsonLines(labelled);
  for (const FailIfOutcome& outcome : outcomes) report.crossed |= outcome.crossed;
  return report;
}

Report ComparisonReport(const EvalRequest& request, const EvalPlan& plan,
                        const eval::EvalComparison& comparison) {
  const std::vector<FailIfOutcome> outcomes = CheckFailIf(plan.fail_if, comparison);
  const std::vector<LabelledResult> labelled = {{"id", &comparison.id}, {"ood", &comparison.ood}};
  Report report;
  if (request.format == "markdown") {
    report.text = EvalComparisonToMarkdown(comparison);
  } else if (request.format == "junit") {
    report.text = RenderJunit(outcomes, labelled);
  } else {
    report.text = DumpJson(EvalComparisonToJson(comparison, SourceOf(request)), 2) + "\n";
  }
  report.per_scene = PerSceneJsonLines(labelled);
  for (const FailIfOutcome& outcome : outcomes) report.crossed |= outcome.crossed;
  return report;
}

int RunEvalCommand(const EvalRequest& request) {
  absl::StatusOr<EvalPlan> plan = PlanEval(request);
  if (!plan.ok()) {
    std::cerr << "trajbench eval: " << plan.status().message() << "\n";
    return kEvalExitUsage;
  }
  absl::StatusOr<plugin_host::Isolation> isolation = plugin_host::ParseIsolation(request.isolation);
  if (!isolation.ok()) {
    std::cerr << "trajbench eval: --isolation: " << isolation.status().message() << "\n";
    return kEvalExitUsage;
  }
  plugin_host::PluginHostOptions host;
  host.library_path = request.plugin;
  host.config_json = request.plugin_config;
  host.isolation = *isolation;
  host.instances = request.threads;
  host.deadline = absl::Milliseconds(request.deadline_ms);
  host.address_space_bytes = request.memory_limit_mb << 20;
  host.max_restarts = static_cast<int>(request.max_restarts);
  absl::StatusOr<std::unique_ptr<predictor::Predictor>> predictor = plugin_host::OpenPlugin(host);
  if (!predictor.ok()) {
    return FailedRun(request,
                     absl::Status(predictor.status().code(),
                                  absl::StrCat("cannot open the plugin ", request.plugin, ": ",
                                               std::string(predictor.status().message()))),
                     std::cout, std::cerr);
  }
  return RunEvalWithPredictor(request, *plan, **predictor, std::cout, std::cerr);
}

}  // namespace

absl::StatusOr<EvalPlan> PlanEval(const EvalRequest& request) {
  EvalPlan plan;
  eval::EvalOptions& options = plan.options;
  if (request.data.empty() || request.data.size() > 2) {
    return absl::InvalidArgumentError(absl::StrCat(
        "--data: give one cache, or an ID and an OoD cache (got ", request.data.size(), ")"));
  }
  if (!request.task.empty()) {
    absl::StatusOr<homogenize::Task> task = homogenize::ParseTask(request.task);
    if (!task.ok())
      return absl::InvalidArgumentError(absl::StrCat("--task: ", task.status().message()));
    options.task = *task;
  }
  if (request.horizon < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("--horizon ", request.horizon, ": steps must be >= 1 (0: the cache's)"));
  }
  if (request.horizon > 0) options.horizon_steps = request.horizon;
  absl::StatusOr<eval::SubsetKind> subset = eval::ParseSubsetKind(request.subset);
  if (!subset.ok())
    return absl::InvalidArgumentError(absl::StrCat("--subset: ", subset.status().message()));
  options.subset = *subset;
  absl::StatusOr<eval::FailurePolicy> policy = eval::ParseFailurePolicy(request.on_failure);
  if (!policy.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("--on-failure: ", policy.status().message()));
  }
  options.policy = *policy;
  if (request.max_failures >= 0) options.max_failures = request.max_failures;
  for (const auto& [flag, value] : {std::pair<const char*, int64_t>{"--threads", request.threads},
                                    {"--modes", request.modes},
                                    {"--rollouts", request.rollouts},
                                    {"--deadline-ms", request.deadline_ms},
                                    {"--memory-limit-mb", request.memory_limit_mb}}) {
    if (value < 1)
      return absl::InvalidArgumentError(absl::StrCat(flag, " ", value, ": must be >= 1"));
  }
  if (request.memory_limit_mb > (int64_t{1} << 24)) {
    return absl::InvalidArgumentError(
        absl::StrCat("--memory-limit-mb ", request.memory_limit_mb, ": at most 16 TiB"));
  }
  if (request.max_restarts < 0 || request.max_restarts > 1000000) {
    return absl::InvalidArgumentError(
        absl::StrCat("--max-restarts ", request.max_restarts, ": must be in [0, 1000000]"));
  }
  if (request.format != "json" && request.format != "markdown" && request.format != "junit") {
    return absl::InvalidArgumentError(
        absl::StrCat("--format ", request.format, ": json, markdown or junit"));
  }
  options.seed = request.seed;
  options.threads = request.threads;
  options.num_modes = request.modes;
  options.num_rollouts = request.rollouts;
  options.stationary_postprocess = !request.no_postprocess;
  options.realism_config = request.config;
  for (const std::string& expression : request.fail_if) {
    absl::StatusOr<FailIf> check = ParseFailIf(expression);
    if (!check.ok()) return check.status();
    if (request.data.size() == 1 &&
        (check->scope == FailIfScope::kOod || check->scope == FailIfScope::kDelta)) {
      return absl::InvalidArgumentError(
          absl::StrCat("--fail-if '", expression,
                       "': ood. and delta. thresholds need an OoD cache (--data twice)"));
    }
    plan.fail_if.push_back(*check);
  }
  return plan;
}

int RunEvalWithPredictor(const EvalRequest& request, const EvalPlan& plan,
                         predictor::Predictor& predictor, std::ostream& out, std::ostream& err) {
  Report report;
  if (request.data.size() == 1) {
    std::optional<ProgressBar> bar(std::in_place, ProgressLabel(request.data[0]), 0);
    absl::StatusOr<eval::EvalResult> result =
        eval::Evaluate(request.data[0], predictor, WithProgress(plan.options, &*bar));
    bar.reset();
    if (!result.ok()) return FailedRun(request, result.status(), out, err);
    report = SingleReport(request, plan, *result);
  } else {
    std::optional<ProgressBar> id_bar(std::in_place, ProgressLabel(request.data[0]), 0);
    absl::StatusOr<eval::EvalResult> id =
        eval::Evaluate(request.data[0], predictor, WithProgress(plan.options, &*id_bar));
    id_bar.reset();
    if (!id.ok()) return FailedRun(request, id.status(), out, err);
    eval::EvalOptions ood_options = plan.options;
    ood_options.task = id->task;
    ood_options.horizon_steps = id->horizon_steps;
    std::optional<ProgressBar> ood_bar(std::in_place, ProgressLabel(request.data[1]), 0);
    absl::StatusOr<eval::EvalResult> ood =
        eval::Evaluate(request.data[1], predictor, WithProgress(ood_options, &*ood_bar));
    ood_bar.reset();
    if (!ood.ok()) return FailedRun(request, ood.status(), out, err);
    report = ComparisonReport(request, plan, eval::CompareRuns(*std::move(id), *std::move(ood)));
  }
  if (request.out.empty()) {
    out << report.text;
  } else if (absl::Status written = WriteFileAtomically(request.out, report.text); !written.ok()) {
    err << "trajbench eval: " << written.message() << "\n";
    return kEvalExitFailed;
  }
  if (!request.per_scene.empty()) {
    if (absl::Status written = WriteFileAtomically(request.per_scene, report.per_scene);
        !written.ok()) {
      err << "trajbench eval: " << written.message() << "\n";
      return kEvalExitFailed;
    }
  }
  return report.crossed ? kEvalExitThresholdCrossed : kEvalExitOk;
}

void AddEvalCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<EvalRequest>();
  CLI::App* command =
      app.add_subcommand("eval", "Evaluate a predictor plugin on scene caches (ID, and OoD)");
  command->add_option("--plugin", request->plugin, "Predictor plugin shared library")->required();
  command->add_option("--plugin-config", request->plugin_config, "Plugin config (JSON)");
  command
      ->add_option("--data", request->data, "Scene cache; give it twice for an ID and an OoD cache")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--task", request->task,
                      "marginal, joint or sim-agents (default: the cache's)");
  command->add_option("--horizon", request->horizon,
                      "Future steps to score (0: the cache's; may be shorter)");
  command->add_option("--subset", request->subset, "all, r20p or c500");
  command->add_option("--seed", request->seed, "Seed of the subset, bootstrap and requests");
  command->add_option("--isolation", request->isolation,
                      "process (sandboxed workers, the default) or inprocess (trusted plugins "
                      "only: no deadline, a crash ends the command)");
  command->add_option("--threads", request->threads, "Parallel scenes (= plugin instances)");
  command->add_option("--deadline-ms", request->deadline_ms,
                      "Per-scene deadline (process isolation)");
  command->add_option("--memory-limit-mb", request->memory_limit_mb,
                      "Address-space limit of each worker in MiB (process isolation)");
  command->add_option("--max-restarts", request->max_restarts,
                      "Worker restarts allowed before the evaluation stops (process isolation)");
  command->add_option("--on-failure", request->on_failure,
                      "fail (stop at the first failed scene) or count");
  command->add_option("--max-failures", request->max_failures,
                      "With --on-failure count: stop when more scenes failed");
  command->add_flag("--no-postprocess", request->no_postprocess,
                    "Score predictions without the stationary-agent post-processing");
  command->add_option("--modes", request->modes, "Modes requested (marginal, joint)");
  command->add_option("--rollouts", request->rollouts, "Rollouts requested (sim agents)");
  command->add_option("--config", request->config, "Sim Agents realism config: 2023, 2024, 2025");
  command->add_option("--out", request->out,
                      "Write the report here (atomically) instead of stdout");
  command->add_option("--format", request->format, "json, markdown or junit");
  command
      ->add_option("--fail-if", request->fail_if,
                   "[id.|ood.|delta.]METRIC(>|>=|<|<=)NUMBER: exit 1 when crossed")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command->add_option("--per-scene", request->per_scene, "Write per-scene JSON lines here");
  command->callback([request, &exit_code] { exit_code = RunEvalCommand(*request); });
}

}  // namespace trajbench::cli
