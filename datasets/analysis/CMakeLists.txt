trajbench_module(
    analysis DEPS trajbench::poly trajbench::scene trajbench::synthetic trajbench::argoverse2
        trajbench::waymo Eigen3::Eigen absl::status absl::statusor absl::strings Threads::Threads)
