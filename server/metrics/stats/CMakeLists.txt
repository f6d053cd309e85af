trajbench_module(metrics_stats DEPS trajbench::metrics_core absl::status absl::statusor
                     absl::strings)
