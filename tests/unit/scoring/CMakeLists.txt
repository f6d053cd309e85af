trajbench_unit_tests(scoring DEPS trajbench::scoring)
