#include "server/plugin_host/plugin_host.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "datasets/scene/status_macros.h"
#include "server/plugin_host/inprocess_predictor.h"
#include "server/plugin_host/process_predictor.h"

namespace trajbench::plugin_host {
namespace {

constexpr char kWorkerName[] = "trajbench-plugin-worker";

bool Executable(const std::filesystem::path& path) { return access(path.c_str(), X_OK) == 0; }

absl::StatusOr<std::string> ResolveWorkerPath(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* env = std::getenv("TRAJBENCH_PLUGIN_WORKER"); env != nullptr && *env != '\0') {
    return std::string(env);
  }
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path beside = self.parent_path() / kWorkerName;
    if (Executable(beside)) return beside.string();
    const std::filesystem::path bin = self.parent_path().parent_path() / "bin" / kWorkerName;
    if (Executable(bin)) return bin.string();
  }
  return absl::NotFoundError(absl::StrCat(
      "cannot find ", kWorkerName,
      ": set PluginHostOptions::worker_path or $TRAJBENCH_PLUGIN_WORKER, or install it next to "
      "the program or in ../bin/"));
}

}  // namespace

absl::StatusOr<Isolation> ParseIsolation(std::string_view name) {
  if (name == "inprocess") return Isolation::kInProcess;
  if (name == "process") return Isolation::kProcess;
  return absl::InvalidArgumentError(
      absl::StrCat("unknown isolation '", std::string(name), "' (expected inprocess or process)"));
}

absl::StatusOr<std::unique_ptr<PluginPredictor>> OpenPluginPredictor(
    const PluginHostOptions& options) {
  if (options.isolation == Isolation::kInProcess) {
    TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<InProcessPredictor> predictor,
                               InProcessPredictor::Open(options));
    return std::unique_ptr<PluginPredictor>(std::move(predictor));
  }
  TRAJBENCH_ASSIGN_OR_RETURN(const std::string worker_path, ResolveWorkerPath(options.worker_path));
  TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<ProcessPredictor> predictor,
                             ProcessPredictor::Open(options, worker_path));
  return std::unique_ptr<PluginPredictor>(std::move(predictor));
}

absl::StatusOr<std::unique_ptr<predictor::Predictor>> OpenPlugin(const PluginHostOptions& options) {
  TRAJBENCH_ASSIGN_OR_RETURN(std::unique_ptr<PluginPredictor> predictor,
                             OpenPluginPredictor(options));
  return std::unique_ptr<predictor::Predictor>(std::move(predictor));
}

}  // namespace trajbench::plugin_host
