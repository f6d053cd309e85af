// Loading a plugin library and creating instances of it (plugins/sdk/trajbench/plugin.h).
//
// PluginLibrary::Open dlopens the library (RTLD_NOW | RTLD_LOCAL), looks up the entry symbol,
// calls it with the host's ABI version and checks the table it returns: not NULL, struct_size
// covering every function pointer, the same ABI major version (the refusal names the library path
// and both versions, e.g. "plugin ABI 2.0, host ABI 1.0"), and every function but destroy set.
// The library stays loaded while a PluginLibrary or an instance created from it lives.
//
// PluginInstance::Create calls create(config_json) and describe, and checks what describe says:
// struct_size covering the fields read, name and version non-NULL, at least one supported task,
// num_modes >= 1. The result is a predictor::PredictorInfo (isolation left empty for the caller).
// Destroying the PluginInstance calls the plugin's destroy.
#ifndef TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_LIBRARY_H_
#define TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_LIBRARY_H_

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "server/predictor/predictor.h"
#include "trajbench/plugin.h"

namespace trajbench::plugin_host {

class PluginLibrary {
 public:
  static absl::StatusOr<std::shared_ptr<const PluginLibrary>> Open(const std::string& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const trajbench_plugin_api& api() const { return *api_; }
  const std::string& path() const { return path_; }

 private:
  PluginLibrary(void* handle, const trajbench_plugin_api* api, std::string path)
      : handle_(handle), api_(api), path_(std::move(path)) {}

  void* handle_;
  const trajbench_plugin_api* api_;
  std::string path_;
};

class PluginInstance {
 public:
  static absl::StatusOr<std::unique_ptr<PluginInstance>> Create(
      std::shared_ptr<const PluginLibrary> library, const std::string& config_json);
  ~PluginInstance();
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;

  const predictor::PredictorInfo& info() const { return info_; }
  const trajbench_plugin_api& api() const { return library_->api(); }
  trajbench_plugin* handle() const { return handle_; }

 private:
  PluginInstance(std::shared_ptr<const PluginLibrary> library, trajbench_plugin* handle)
      : library_(std::move(library)), handle_(handle) {}

  std::shared_ptr<const PluginLibrary> library_;
  trajbench_plugin* handle_;
  predictor::PredictorInfo info_;
};

}  // namespace trajbench::plugin_host

#endif  // TRAJBENCH_SERVER_PLUGIN_HOST_PLUGIN_LIBRARY_H_
