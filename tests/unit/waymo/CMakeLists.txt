trajbench_unit_tests(waymo DEPS trajbench::waymo)
