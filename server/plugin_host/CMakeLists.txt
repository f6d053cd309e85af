trajbench_module(plugin_host DEPS trajbench::predictor trajbench::scene trajbench::metrics_core
  trajbench::plugin_sdk PkgConfig::SECCOMP absl::status absl::statusor absl::strings absl::time
  ${CMAKE_DL_LIBS} Threads::Threads)

add_executable(trajbench-plugin-worker worker/main.cc)
target_link_libraries(trajbench-plugin-worker PRIVATE trajbench::plugin_host)
