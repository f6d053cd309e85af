trajbench_module(waymo DEPS trajbench::scene trajbench::waymo_proto absl::status absl::statusor
  absl::strings LibArchive::LibArchive)
