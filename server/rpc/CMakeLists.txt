trajbench_module(rpc DEPS trajbench::service_proto trajbench::wire trajbench::store trajbench::suites
                    trajbench::scoring trajbench::plugin_host trajbench::eval gRPC::grpc++
                    gRPC::grpc++_reflection nlohmann_json::nlohmann_json absl::status absl::statusor
                    absl::strings Threads::Threads)
