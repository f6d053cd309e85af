# Helpers shared by the bundled baseline plugins (state extraction, lane paths, request checks).
trajbench_module(baseline_common DEPS trajbench::plugin_sdk nlohmann_json::nlohmann_json
                 Eigen3::Eigen)
