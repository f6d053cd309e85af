trajbench_unit_tests(homogenize DEPS trajbench::homogenize trajbench::argoverse2)
