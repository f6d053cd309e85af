trajbench_unit_tests(eval DEPS trajbench::eval)
