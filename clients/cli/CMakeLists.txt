file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER cli_sources EXCLUDE REGEX ".*/main\\.cc$")
add_library(trajbench_cli STATIC ${cli_sources})
target_include_directories(trajbench_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(trajbench_cli PRIVATE TRAJBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(trajbench_cli PUBLIC
  trajbench::poly trajbench::argoverse2 trajbench::waymo trajbench::homogenize trajbench::cache
  trajbench::synthetic trajbench::metrics_realism trajbench::metrics_stats trajbench::metrics_marginal
  trajbench::metrics_waymo_motion trajbench::eval trajbench::plugin_host trajbench::analysis
  trajbench::store trajbench::suites trajbench::wire trajbench::scoring trajbench::rpc
  trajbench::service_proto gRPC::grpc++ CLI11::CLI11 nlohmann_json::nlohmann_json absl::status
  absl::statusor absl::strings absl::str_format Threads::Threads)
add_library(trajbench::cli ALIAS trajbench_cli)

add_executable(trajbench main.cc)
target_link_libraries(trajbench PRIVATE trajbench::cli)
