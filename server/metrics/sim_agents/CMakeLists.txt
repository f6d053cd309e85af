trajbench_module(metrics_sim_agents DEPS trajbench::scene Eigen3::Eigen absl::status absl::statusor
                     absl::strings)
