trajbench_module(metrics_marginal DEPS trajbench::metrics_core trajbench::metrics_sim_agents
                     trajbench::scene absl::status absl::statusor absl::strings)
