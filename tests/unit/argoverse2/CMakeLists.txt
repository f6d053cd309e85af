trajbench_unit_tests(argoverse2 DEPS trajbench::argoverse2 nlohmann_json::nlohmann_json)
