trajbench_unit_tests(wire DEPS trajbench::wire)
