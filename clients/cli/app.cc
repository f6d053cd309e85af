#include "clients/cli/app.h"

#include <CLI/CLI.hpp>
#include <iostream>

namespace trajbench::cli {

int RunApp(int argc, char** argv) {
  CLI::App app{"trajbench: benchmark for traffic-scene prediction"};
  app.require_subcommand(1);
  CLI::App* version = app.add_subcommand("version", "Print the trajbench version");
  version->callback([] { std::cout << "trajbench " << TRAJBENCH_VERSION << "\n"; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return 0;
}

}  // namespace trajbench::cli
