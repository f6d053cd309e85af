trajbench_unit_tests(metrics_stats DEPS trajbench::metrics_stats)
