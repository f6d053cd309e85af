trajbench_unit_tests(metrics_core DEPS trajbench::metrics_core)
