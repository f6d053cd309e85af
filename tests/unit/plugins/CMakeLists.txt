# Tests of the bundled baseline plugins: each test program loads the built libraries with dlopen.
trajbench_unit_tests(plugins DEPS trajbench::plugin_sdk Eigen3::Eigen ${CMAKE_DL_LIBS})

set(plugin_tests constant_velocity lane_follow poly_kalman sim_sampler malformed_view
  synthetic_scenes)
set(plugin_names constant_velocity lane_follow poly_kalman sim_sampler)
foreach(test ${plugin_tests})
  set(test_target plugins_${test}_test)
  if(NOT TARGET ${test_target})
    continue()
  endif()
  target_include_directories(${test_target} PRIVATE ${PROJECT_SOURCE_DIR})
  foreach(name ${plugin_names})
    if(NOT TARGET trajbench_plugin_${name})
      continue()
    endif()
    string(TOUPPER ${name} upper)
    target_compile_definitions(${test_target}
      PRIVATE ${upper}_PATH="$<TARGET_FILE:trajbench_plugin_${name}>")
    add_dependencies(${test_target} trajbench_plugin_${name})
  endforeach()
endforeach()

# The end-to-end comparison on synthetic homogenized scenes needs the host's scene flattening.
if(TARGET plugins_synthetic_scenes_test)
  target_link_libraries(plugins_synthetic_scenes_test
    PRIVATE trajbench::plugin_host trajbench::synthetic trajbench::homogenize)
endif()
