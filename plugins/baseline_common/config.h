// Reading a plugin's JSON configuration: parse errors, unknown keys and out-of-range values throw
// plugin::Error(TRAJBENCH_INVALID_ARGUMENT) with a message naming the plugin and the key.
#ifndef TRAJBENCH_PLUGINS_BASELINE_COMMON_CONFIG_H_
#define TRAJBENCH_PLUGINS_BASELINE_COMMON_CONFIG_H_

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace trajbench::baselines {

// Parses `config_json` (must be a JSON object) whose keys must all be in `allowed_keys`.
nlohmann::json ParseConfig(const std::string& plugin_name, const std::string& config_json,
                           std::initializer_list<const char*> allowed_keys);

// The integer at `key` in [min_value, max_value], or `default_value` when absent.
int ConfigInt(const std::string& plugin_name, const nlohmann::json& config, const char* key,
              int default_value, int min_value, int max_value);

// The finite number at `key` in [min_value, max_value], or `default_value` when absent.
double ConfigDouble(const std::string& plugin_name, const nlohmann::json& config, const char* key,
                    double default_value, double min_value, double max_value);

}  // namespace trajbench::baselines

#endif  // TRAJBENCH_PLUGINS_BASELINE_COMMON_CONFIG_H_
