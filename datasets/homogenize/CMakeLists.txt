trajbench_module(homogenize DEPS trajbench::scene trajbench::poly trajbench::argoverse2 absl::status
                     absl::statusor absl::strings)
