trajbench_module(metrics_waymo_motion DEPS trajbench::metrics_core trajbench::scene trajbench::waymo
                     absl::status absl::statusor absl::strings)
