trajbench_module(wire DEPS trajbench::service_proto trajbench::scene trajbench::homogenize
                     trajbench::metrics_core trajbench::predictor absl::status absl::statusor absl::strings)
