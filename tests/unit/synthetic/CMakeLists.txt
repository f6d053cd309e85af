trajbench_unit_tests(synthetic DEPS trajbench::synthetic)
