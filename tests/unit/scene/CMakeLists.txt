trajbench_unit_tests(scene DEPS trajbench::scene)
