# Build helpers shared by every module.

# trajbench_module(NAME DEPS dep...)
# A static library `trajbench_<NAME>` from every .cc file of the calling directory (an interface
# library when there is none). Sources are
# picked up by glob (re-checked at build time) so that adding a file to a module needs no edit here.
function(trajbench_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  if(sources)
    add_library(trajbench_${name} STATIC ${sources})
    target_include_directories(trajbench_${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(trajbench_${name} PUBLIC ${ARG_DEPS})
  else()
    # A module of headers only.
    add_library(trajbench_${name} INTERFACE)
    target_include_directories(trajbench_${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(trajbench_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(trajbench::${name} ALIAS trajbench_${name})
endfunction()

# trajbench_unit_tests(MODULE DEPS dep...)
# One GoogleTest program per *_test.cc of the calling directory, each registered with CTest under
# the name `<MODULE>.<Suite>.<Test>` with label `unit`. Tests run with the repository root as working directory so
# that they can find ../shared/data.
function(trajbench_unit_tests module)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  foreach(source ${tests})
    get_filename_component(stem ${source} NAME_WE)
    set(target ${module}_${stem})
    add_executable(${target} ${source})
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gmock GTest::gtest_main)
    gtest_discover_tests(${target}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      TEST_PREFIX "${module}."
      PROPERTIES LABELS unit
      DISCOVERY_MODE PRE_TEST)
  endforeach()
endfunction()
