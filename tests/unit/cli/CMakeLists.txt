trajbench_unit_tests(cli DEPS trajbench::cli)
