# The service's tests start real servers on loopback, in this process or as `trajbench serve`
# child processes, and submit the bundled plugins.
trajbench_unit_tests(rpc DEPS trajbench::rpc trajbench::cli)

file(GLOB rpc_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${rpc_tests})
  get_filename_component(stem ${source} NAME_WE)
  add_dependencies(rpc_${stem} trajbench trajbench-plugin-worker trajbench_plugin_constant_velocity
    trajbench_plugin_poly_kalman trajbench_plugin_lane_follow trajbench_plugin_sim_sampler
    trajbench_plugin_fault)
  target_compile_definitions(rpc_${stem} PRIVATE
    TRAJBENCH_BINARY_PATH="$<TARGET_FILE:trajbench>"
    TRAJBENCH_PLUGIN_WORKER_PATH="$<TARGET_FILE:trajbench-plugin-worker>"
    TRAJBENCH_PLUGIN_DIR="$<TARGET_FILE_DIR:trajbench_plugin_fault>")
endforeach()
