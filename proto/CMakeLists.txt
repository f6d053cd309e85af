# Generated C++ for the wire contracts: one library per proto package, each generated into
# ${CMAKE_CURRENT_BINARY_DIR}/<package dir>/ so that users include "<package dir>/<file>.pb.h".

# trajbench_proto_library(NAME PROTOS file...)
# A static library `trajbench_<NAME>_proto` (alias trajbench::<NAME>_proto) of the C++ generated
# from the given .proto files (paths relative to this directory, imports resolved from here).
function(trajbench_proto_library name)
  cmake_parse_arguments(ARG "" "" "PROTOS" ${ARGN})
  set(target trajbench_${name}_proto)
  add_library(${target} STATIC ${ARG_PROTOS})
  protobuf_generate(TARGET ${target} LANGUAGE cpp IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
    PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${target} PUBLIC protobuf::libprotobuf)
  add_library(trajbench::${name}_proto ALIAS ${target})
endfunction()

trajbench_proto_library(waymo PROTOS
  waymo/map.proto
  waymo/scenario.proto
  waymo/sim_agents_submission.proto
  waymo/motion_submission.proto)

# The service contract: messages plus the gRPC stubs (<file>.grpc.pb.h).
trajbench_proto_library(service PROTOS
  trajbench/v1/scene.proto
  trajbench/v1/results.proto
  trajbench/v1/service.proto)
protobuf_generate(TARGET trajbench_service_proto LANGUAGE grpc
  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(trajbench_service_proto PUBLIC gRPC::grpc++)
