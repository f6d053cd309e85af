# The Python client: stubs of proto/trajbench/v1 generated at build time (protoc --python_out and
# the gRPC Python plugin) and the trajbench_client package, both under ${CMAKE_BINARY_DIR}/python
# (PYTHONPATH for /usr/bin/python3, which has Debian's grpcio and protobuf).
find_program(TRAJBENCH_GRPC_PYTHON_PLUGIN grpc_python_plugin PATHS /usr/bin)
if(NOT TRAJBENCH_GRPC_PYTHON_PLUGIN)
  message(STATUS "grpc_python_plugin not found: the Python client is not built")
  return()
endif()
if(TARGET protobuf::protoc)
  set(trajbench_protoc $<TARGET_FILE:protobuf::protoc>)
else()
  find_program(trajbench_protoc protoc REQUIRED)
endif()

set(python_out ${CMAKE_BINARY_DIR}/python)
set(proto_root ${PROJECT_SOURCE_DIR}/proto)
set(proto_names scene results service)
set(proto_files)
set(stub_files)
foreach(name ${proto_names})
  list(APPEND proto_files ${proto_root}/trajbench/v1/${name}.proto)
  list(APPEND stub_files ${python_out}/trajbench/v1/${name}_pb2.py
       ${python_out}/trajbench/v1/${name}_pb2_grpc.py)
endforeach()
add_custom_command(
  OUTPUT ${stub_files} ${python_out}/trajbench/__init__.py ${python_out}/trajbench/v1/__init__.py
  COMMAND ${CMAKE_COMMAND} -E make_directory ${python_out}/trajbench/v1
  COMMAND ${trajbench_protoc} -I ${proto_root} --python_out=${python_out}
          --grpc_python_out=${python_out}
          --plugin=protoc-gen-grpc_python=${TRAJBENCH_GRPC_PYTHON_PLUGIN} ${proto_files}
  COMMAND ${CMAKE_COMMAND} -E touch ${python_out}/trajbench/__init__.py
          ${python_out}/trajbench/v1/__init__.py
  DEPENDS ${proto_files}
  COMMENT "Generating the Python stubs of trajbench/v1"
  VERBATIM)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trajbench_client/*.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(file_name ${source} NAME)
  set(copy ${python_out}/trajbench_client/${file_name})
  add_custom_command(OUTPUT ${copy}
                     COMMAND ${CMAKE_COMMAND} -E copy ${source} ${copy}
                     DEPENDS ${source}
                     VERBATIM)
  list(APPEND package_copies ${copy})
endforeach()
add_custom_target(trajbench_python ALL DEPENDS ${stub_files} ${package_copies})

# Remote evaluation from Python and from `trajbench remote-eval` against a live `trajbench serve`
# on loopback: both give the metrics of a local `trajbench eval` of the same model.
add_test(NAME e2e.python_remote_eval
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/remote_eval_e2e_test.py
                 --trajbench $<TARGET_FILE:trajbench>
                 --plugin $<TARGET_FILE:trajbench_plugin_constant_velocity>
                 --example ${CMAKE_CURRENT_SOURCE_DIR}/examples/constant_velocity.py
                 --work ${CMAKE_CURRENT_BINARY_DIR}/remote_eval_e2e)
set_tests_properties(e2e.python_remote_eval PROPERTIES LABELS e2e TIMEOUT 900
                     ENVIRONMENT "PYTHONPATH=${python_out}")
