find_package(zstd CONFIG REQUIRED)
find_package(ZLIB REQUIRED)

trajbench_module(cache DEPS trajbench::scene absl::status absl::statusor absl::strings
  zstd::libzstd_shared ZLIB::ZLIB)
