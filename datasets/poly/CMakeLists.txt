trajbench_module(poly DEPS trajbench::scene Eigen3::Eigen absl::status absl::statusor absl::strings)
