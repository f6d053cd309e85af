trajbench_module(cache DEPS trajbench::scene absl::status absl::statusor absl::strings)
