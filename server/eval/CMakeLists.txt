trajbench_module(eval DEPS trajbench::predictor trajbench::cache trajbench::homogenize
                     trajbench::metrics_marginal trajbench::metrics_realism trajbench::metrics_stats
                     absl::status absl::statusor absl::strings Threads::Threads)
