trajbench_plugin(sim_sampler DEPS trajbench::baseline_common)
