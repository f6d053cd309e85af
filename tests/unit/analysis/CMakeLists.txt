trajbench_unit_tests(analysis DEPS trajbench::analysis)
