trajbench_plugin(poly_kalman DEPS trajbench::baseline_common trajbench::poly)
