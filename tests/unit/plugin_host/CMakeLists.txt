# Fixture libraries for the ABI handshake tests: one reporting the next major ABI version, one
# without the entry symbol.
add_library(plugin_host_fixture_abi_next SHARED fixtures/abi_next_plugin.c)
target_link_libraries(plugin_host_fixture_abi_next PRIVATE trajbench::plugin_sdk)
add_library(plugin_host_fixture_no_entry SHARED fixtures/no_entry_plugin.c)
# A worker stand-in that breaks the worker protocol (fixtures/hostile_worker.cc).
add_executable(plugin_host_fixture_hostile_worker fixtures/hostile_worker.cc)
target_link_libraries(plugin_host_fixture_hostile_worker PRIVATE trajbench::plugin_host)

trajbench_unit_tests(plugin_host DEPS trajbench::plugin_host)

file(GLOB plugin_host_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(source ${plugin_host_tests})
  get_filename_component(stem ${source} NAME_WE)
  add_dependencies(plugin_host_${stem} trajbench_plugin_fault trajbench-plugin-worker
    plugin_host_fixture_abi_next plugin_host_fixture_no_entry plugin_host_fixture_hostile_worker)
  target_compile_definitions(plugin_host_${stem} PRIVATE
    TRAJBENCH_FAULT_PLUGIN_PATH="$<TARGET_FILE:trajbench_plugin_fault>"
    TRAJBENCH_PLUGIN_WORKER_PATH="$<TARGET_FILE:trajbench-plugin-worker>"
    TRAJBENCH_ABI_NEXT_PLUGIN_PATH="$<TARGET_FILE:plugin_host_fixture_abi_next>"
    TRAJBENCH_NO_ENTRY_PLUGIN_PATH="$<TARGET_FILE:plugin_host_fixture_no_entry>"
    TRAJBENCH_HOSTILE_WORKER_PATH="$<TARGET_FILE:plugin_host_fixture_hostile_worker>")
endforeach()
