# The plugin SDK (plain C ABI + header-only C++ helper) and the bundled plugins, each a shared
# library build/lib/libtrajbench_<name>.so.
add_library(trajbench_plugin_sdk INTERFACE)
target_include_directories(trajbench_plugin_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/sdk)
add_library(trajbench::plugin_sdk ALIAS trajbench_plugin_sdk)

# trajbench_plugin(NAME DEPS dep...)
# A plugin library `libtrajbench_<NAME>.so` (target trajbench_plugin_<NAME>) from every .cc file of
# the calling directory. Only the entry symbol is exported: everything else, including the static
# project libraries it links, stays hidden so that two plugins never clash in one process.
function(trajbench_plugin name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  set(target trajbench_plugin_${name})
  add_library(${target} SHARED ${sources})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME trajbench_${name}
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE trajbench::plugin_sdk ${ARG_DEPS})
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
endfunction()

add_subdirectory(baseline_common)
add_subdirectory(constant_velocity)
add_subdirectory(poly_kalman)
add_subdirectory(lane_follow)
add_subdirectory(sim_sampler)
add_subdirectory(fault)
