trajbench_module(scene DEPS Eigen3::Eigen absl::status absl::statusor absl::strings)
