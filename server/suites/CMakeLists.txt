trajbench_module(suites DEPS trajbench::eval trajbench::store trajbench::cache nlohmann_json::nlohmann_json
                       absl::status absl::statusor absl::strings)
