find_package(Snappy CONFIG REQUIRED)
find_package(zstd CONFIG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

trajbench_module(argoverse2 DEPS trajbench::scene absl::status absl::statusor absl::strings
  nlohmann_json::nlohmann_json Snappy::snappy zstd::libzstd_shared ZLIB::ZLIB PkgConfig::LZ4)
