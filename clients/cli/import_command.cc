#include "clients/cli/import_command.h"

#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/str_cat.h"
#include "clients/cli/progress_bar.h"
#include "datasets/homogenize/task.h"

namespace trajbench::cli {
namespace {

struct ImportRequest {
  std::string dataset;
  std::vector<std::string> raw;
  std::string task;
  std::optional<int> horizon;
  int threads = 1;
  std::string split = "val";
  bool skip_invalid = false;
  std::string out;
};

int RunImportCommand(const ImportRequest& request) {
  ImportOptions options;
  options.dataset =
      request.dataset == "a2" ? scene::DatasetId::kArgoverse2 : scene::DatasetId::kWaymo;
  options.raw_paths = request.raw;
  absl::StatusOr<homogenize::Task> task = homogenize::ParseTask(request.task);
  if (!task.ok()) {
    std::cerr << "trajbench import: " << task.status().message() << "\n";
    return 2;
  }
  options.homogenize.task = *task;
  options.homogenize.horizon_steps = request.horizon;
  options.threads = request.threads;
  options.split = request.split;
  options.skip_invalid = request.skip_invalid;
  options.out = request.out;
  ProgressBar bar("import " + request.dataset, 0);
  absl::StatusOr<ImportSummary> summary = RunImport(
      options,
      [&bar](int64_t done, int64_t total) {
        bar.SetTotal(total);
        bar.Update(done);
      },
      [&bar](const absl::Status& status) {
        bar.Print(absl::StrCat("trajbench import: skipped: ", std::string(status.message())));
      });
  bar.Finish();
  if (!summary.ok()) {
    std::cerr << "trajbench import: " << summary.status().message() << "\n";
    return 1;
  }
  std::cout << ImportSummaryToJson(*summary, request.out).dump() << "\n";
  return 0;
}

}  // namespace

nlohmann::json ImportSummaryToJson(const ImportSummary& summary, const std::string& out) {
  const homogenize::HomogenizeReport& report = summary.report;
  return nlohmann::json{
      {"scenes_in", report.scenes_in},
      {"scenes_out", report.scenes_out},
      {"dropped", report.dropped},
      {"decisions", report.decisions},
      {"seconds", summary.seconds},
      {"scenes_per_second",
       summary.seconds > 0.0 ? static_cast<double>(report.scenes_in) / summary.seconds : 0.0},
      {"out", out},
  };
}

void AddImportCommand(CLI::App& app, int& exit_code) {
  auto request = std::make_shared<ImportRequest>();
  CLI::App* command =
      app.add_subcommand("import", "Homogenize raw A2 / WO files into a scene cache");
  command->add_option("--dataset", request->dataset, "a2 or wo")
      ->required()
      ->check(CLI::IsMember({"a2", "wo"}));
  command->add_option("--raw", request->raw, "A2 scenario dirs, WO shards, or dirs holding them")
      ->required()
      ->expected(1, -1);
  command->add_option("--task", request->task, "marginal, joint or sim-agents")
      ->required()
      ->check(CLI::IsMember({"marginal", "joint", "sim-agents"}));
  command
      ->add_option("--horizon", request->horizon,
                   "Future steps (default: A2 60, WO 41; 41 for cross-dataset comparisons)")
      ->check(CLI::Range(1, 1000));
  command->add_option("--threads", request->threads, "Worker threads")
      ->default_val(1)
      ->check(CLI::Range(1, 256));
  command->add_option("--split", request->split, "Split name stored in the cache header")
      ->default_val("val");
  command->add_flag("--skip-invalid", request->skip_invalid,
                    "Count unreadable or invalid raw scenes as dropped instead of failing");
  command->add_option("--out", request->out, "Cache file to write")->required();
  command->callback([request, &exit_code] { exit_code = RunImportCommand(*request); });
}

}  // namespace trajbench::cli
