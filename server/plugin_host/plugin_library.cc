#include "server/plugin_host/plugin_library.h"

#include <dlfcn.h>

#include <cstddef>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace trajbench::plugin_host {
namespace {

std::string Message(const char* message) {
  return message != nullptr ? std::string(message) : std::string("(no message)");
}

}  // namespace

absl::StatusOr<std::shared_ptr<const PluginLibrary>> PluginLibrary::Open(const std::string& path) {
  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    return absl::NotFoundError(absl::StrCat("plugin '", path, "': cannot load: ", Message(error)));
  }
  auto refuse = [&](const std::string& why) {
    dlclose(handle);
    return absl::FailedPreconditionError(absl::StrCat("plugin '", path, "': ", why));
  };
  void* symbol = dlsym(handle, TRAJBENCH_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    return refuse(absl::StrCat("no entry symbol ", TRAJBENCH_PLUGIN_ENTRY_SYMBOL));
  }
  const auto entry = reinterpret_cast<trajbench_plugin_entry_fn>(symbol);
  const trajbench_plugin_api* api = entry(TRAJBENCH_PLUGIN_ABI_MAJOR, TRAJBENCH_PLUGIN_ABI_MINOR);
  if (api == nullptr) {
    return refuse(absl::StrCat("the plugin cannot serve host ABI ", TRAJBENCH_PLUGIN_ABI_MAJOR, ".",
                               TRAJBENCH_PLUGIN_ABI_MINOR, " (entry returned NULL)"));
  }
  constexpr size_t kNeeded = offsetof(trajbench_plugin_api, destroy) + sizeof(api->destroy);
  if (api->struct_size < offsetof(trajbench_plugin_api, abi_minor) + sizeof(api->abi_minor)) {
    return refuse(absl::StrCat("function table of ", api->struct_size, " bytes is too small"));
  }
  if (api->abi_major != TRAJBENCH_PLUGIN_ABI_MAJOR) {
    return refuse(absl::StrCat("incompatible ABI: plugin ABI ", api->abi_major, ".", api->abi_minor,
                               ", host ABI ", TRAJBENCH_PLUGIN_ABI_MAJOR, ".",
                               TRAJBENCH_PLUGIN_ABI_MINOR));
  }
  if (api->struct_size < kNeeded) {
    return refuse(absl::StrCat("function table of ", api->struct_size, " bytes, at least ", kNeeded,
                               " expected"));
  }
  if (api->create == nullptr || api->describe == nullptr || api->predict == nullptr) {
    return refuse("function table lacks create, describe or predict");
  }
  return std::shared_ptr<const PluginLibrary>(new PluginLibrary(handle, api, path));
}

PluginLibrary::~PluginLibrary() { dlclose(handle_); }

absl::StatusOr<std::unique_ptr<PluginInstance>> PluginInstance::Create(
    std::shared_ptr<const PluginLibrary> library, const std::string& config_json) {
  const trajbench_plugin_api& api = library->api();
  const std::string& path = library->path();
  trajbench_plugin* handle = nullptr;
  const char* message = nullptr;
  const trajbench_status created = api.create(config_json.c_str(), &handle, &message);
  if (created != TRAJBENCH_OK || handle == nullptr) {
    return absl::FailedPreconditionError(absl::StrCat("plugin '", path, "': create failed (code ",
                                                      created, "): ", Message(message)));
  }
  std::unique_ptr<PluginInstance> instance(new PluginInstance(std::move(library), handle));
  trajbench_plugin_info info{};
  info.struct_size = sizeof(info);
  message = nullptr;
  const trajbench_status described = api.describe(handle, &info, &message);
  if (described != TRAJBENCH_OK) {
    return absl::FailedPreconditionError(absl::StrCat("plugin '", path, "': describe failed (code ",
                                                      described, "): ", Message(message)));
  }
  if (info.struct_size < offsetof(trajbench_plugin_info, thread_safe) + sizeof(info.thread_safe)) {
    return absl::FailedPreconditionError(absl::StrCat("plugin '", path, "': describe wrote ",
                                                      info.struct_size, " bytes, ", sizeof(info),
                                                      " expected"));
  }
  if (info.name == nullptr || info.version == nullptr) {
    return absl::FailedPreconditionError(
        absl::StrCat("plugin '", path, "': describe left name or version NULL"));
  }
  constexpr uint32_t kAllTasks =
      TRAJBENCH_TASK_MARGINAL | TRAJBENCH_TASK_JOINT | TRAJBENCH_TASK_SIM_AGENTS;
  if ((info.supported_tasks & kAllTasks) == 0) {
    return absl::FailedPreconditionError(
        absl::StrCat("plugin '", path, "': describe reports no supported task"));
  }
  if (info.num_modes < 1) {
    return absl::FailedPreconditionError(
        absl::StrCat("plugin '", path, "': describe reports ", info.num_modes, " modes"));
  }
  predictor::PredictorInfo& out = instance->info_;
  out.name = info.name;
  out.version = info.version;
  out.parameter_count = info.parameter_count;
  out.marginal = (info.supported_tasks & TRAJBENCH_TASK_MARGINAL) != 0;
  out.joint = (info.supported_tasks & TRAJBENCH_TASK_JOINT) != 0;
  out.sim_agents = (info.supported_tasks & TRAJBENCH_TASK_SIM_AGENTS) != 0;
  out.num_modes = info.num_modes;
  out.thread_safe = info.thread_safe != 0;
  return instance;
}

PluginInstance::~PluginInstance() {
  if (library_->api().destroy != nullptr) library_->api().destroy(handle_);
}

}  // namespace trajbench::plugin_host
