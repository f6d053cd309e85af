trajbench_module(synthetic DEPS trajbench::scene trajbench::poly trajbench::argoverse2
                     trajbench::waymo absl::status absl::statusor absl::strings absl::str_format)
