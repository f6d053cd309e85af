trajbench_module(predictor DEPS trajbench::scene trajbench::homogenize trajbench::metrics_core
  absl::status absl::statusor)
