#include "plugins/baseline_common/config.h"

#include <cmath>

#include "trajbench/plugin.hpp"

namespace trajbench::baselines {
namespace {

[[noreturn]] void Fail(const std::string& plugin_name, const std::string& what) {
  throw plugin::Error(TRAJBENCH_INVALID_ARGUMENT, plugin_name + " config: " + what);
}

}  // namespace

nlohmann::json ParseConfig(const std::string& plugin_name, const std::string& config_json,
                           std::initializer_list<const char*> allowed_keys) {
  nlohmann::json config = nlohmann::json::parse(config_json, nullptr, /*allow_exceptions=*/false);
  if (config.is_discarded()) Fail(plugin_name, "not valid JSON");
  if (!config.is_object()) Fail(plugin_name, "must be a JSON object");
  for (const auto& [key, value] : config.items()) {
    bool known = false;
    for (const char* allowed : allowed_keys) known = known || key == allowed;
    if (!known) Fail(plugin_name, "unknown key \"" + key + "\"");
  }
  return config;
}

int ConfigInt(const std::string& plugin_name, const nlohmann::json& config, const char* key,
              int default_value, int min_value, int max_value) {
  if (!config.contains(key)) return default_value;
  const nlohmann::json& value = config.at(key);
  if (!value.is_number_integer())
    Fail(plugin_name, std::string("\"") + key + "\" must be an integer");
  const int64_t number = value.get<int64_t>();
  if (number < min_value || number > max_value) {
    Fail(plugin_name, std::string("\"") + key + "\" = " + std::to_string(number) + " outside [" +
                          std::to_string(min_value) + ", " + std::to_string(max_value) + "]");
  }
  return static_cast<int>(number);
}

double ConfigDouble(const std::string& plugin_name, const nlohmann::json& config, const char* key,
                    double default_value, double min_value, double max_value) {
  if (!config.contains(key)) return default_value;
  const nlohmann::json& value = config.at(key);
  if (!value.is_number()) Fail(plugin_name, std::string("\"") + key + "\" must be a number");
  const double number = value.get<double>();
  if (!std::isfinite(number) || number < min_value || number > max_value) {
    Fail(plugin_name, std::string("\"") + key + "\" = " + value.dump() + " outside [" +
                          std::to_string(min_value) + ", " + std::to_string(max_value) + "]");
  }
  return number;
}

}  // namespace trajbench::baselines
