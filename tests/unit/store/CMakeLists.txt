trajbench_unit_tests(store DEPS trajbench::store)
