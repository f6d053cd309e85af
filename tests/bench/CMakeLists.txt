# One Google Benchmark program per *_bench.cc. Each is also registered with CTest as a one-shot
# smoke run (label `bench`) so that the benchmarks keep compiling and running; real figures come
# from scripts/bench.
file(GLOB benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${benches})
  get_filename_component(stem ${source} NAME_WE)
  add_executable(${stem} ${source})
  set_target_properties(${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  target_link_libraries(${stem} PRIVATE trajbench::poly trajbench::argoverse2 trajbench::waymo
    trajbench::homogenize trajbench::cache trajbench::synthetic trajbench::cli trajbench::metrics_marginal
    trajbench::metrics_realism trajbench::metrics_waymo_motion trajbench::metrics_stats
    benchmark::benchmark_main)
  add_test(NAME bench.${stem}.smoke
           COMMAND ${stem} --benchmark_min_time=0 --benchmark_repetitions=1
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(bench.${stem}.smoke PROPERTIES LABELS "bench")
endforeach()

# The plugin-host round trip needs the trivial (fault, mode none) plugin and the worker executable.
target_link_libraries(plugin_host_bench PRIVATE trajbench::plugin_host)
add_dependencies(plugin_host_bench trajbench_plugin_fault trajbench-plugin-worker)
target_compile_definitions(plugin_host_bench PRIVATE
  TRAJBENCH_FAULT_PLUGIN_PATH="$<TARGET_FILE:trajbench_plugin_fault>"
  TRAJBENCH_PLUGIN_WORKER_PATH="$<TARGET_FILE:trajbench-plugin-worker>")

# End-to-end evaluation of the constant_velocity baseline, in-process and in worker processes.
target_link_libraries(eval_bench PRIVATE trajbench::eval trajbench::plugin_host)
add_dependencies(eval_bench trajbench_plugin_constant_velocity trajbench-plugin-worker)
target_compile_definitions(eval_bench PRIVATE
  TRAJBENCH_CONSTANT_VELOCITY_PLUGIN_PATH="$<TARGET_FILE:trajbench_plugin_constant_velocity>"
  TRAJBENCH_PLUGIN_WORKER_PATH="$<TARGET_FILE:trajbench-plugin-worker>")
