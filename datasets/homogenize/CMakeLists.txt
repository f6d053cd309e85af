trajbench_module(homogenize DEPS trajbench::scene trajbench::poly absl::status absl::statusor
  absl::strings)
