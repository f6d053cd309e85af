trajbench_module(metrics_core DEPS trajbench::scene absl::status absl::statusor absl::strings)
