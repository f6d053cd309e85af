trajbench_module(store DEPS SQLite::SQLite3 trajbench::argoverse2 absl::status absl::statusor absl::strings
                      Threads::Threads)
