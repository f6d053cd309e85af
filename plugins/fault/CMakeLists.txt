trajbench_plugin(fault DEPS nlohmann_json::nlohmann_json)
