trajbench_module(metrics_realism DEPS trajbench::metrics_sim_agents trajbench::metrics_core
                     trajbench::scene trajbench::waymo trajbench::argoverse2 absl::status
                     absl::statusor absl::strings)
