trajbench_unit_tests(homogenize DEPS trajbench::homogenize)
