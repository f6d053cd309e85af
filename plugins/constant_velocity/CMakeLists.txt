trajbench_plugin(constant_velocity DEPS trajbench::baseline_common)
