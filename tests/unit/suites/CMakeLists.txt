trajbench_unit_tests(suites DEPS trajbench::suites)
