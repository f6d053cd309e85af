trajbench_module(waymo DEPS trajbench::scene absl::status absl::statusor absl::strings)
