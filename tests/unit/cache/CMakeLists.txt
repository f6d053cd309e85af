trajbench_unit_tests(cache DEPS trajbench::cache)
