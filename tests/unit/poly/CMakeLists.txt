trajbench_unit_tests(poly DEPS trajbench::poly)
