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
