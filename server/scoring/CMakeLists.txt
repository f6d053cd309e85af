trajbench_module(scoring DEPS trajbench::scene trajbench::argoverse2 trajbench::waymo
                        trajbench::homogenize trajbench::cache trajbench::metrics_realism
                        trajbench::metrics_stats trajbench::metrics_marginal
                        trajbench::metrics_waymo_motion trajbench::eval
                        absl::status absl::statusor absl::strings Threads::Threads)
