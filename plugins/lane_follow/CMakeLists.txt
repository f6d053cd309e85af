trajbench_plugin(lane_follow DEPS trajbench::baseline_common)
