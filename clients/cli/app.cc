#include "clients/cli/app.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "clients/cli/admin_command.h"
#include "clients/cli/analyze_command.h"
#include "clients/cli/demo_command.h"
#include "clients/cli/eval_command.h"
#include "clients/cli/import_command.h"
#include "clients/cli/inspect_command.h"
#include "clients/cli/leaderboard_command.h"
#include "clients/cli/poly_fit_command.h"
#include "clients/cli/remote_eval_command.h"
#include "clients/cli/score_command.h"
#include "clients/cli/score_remote_command.h"
#include "clients/cli/serve_command.h"
#include "clients/cli/status_command.h"
#include "clients/cli/submit_command.h"
#include "clients/cli/synth_command.h"

namespace trajbench::cli {

int RunApp(int argc, char** argv) {
  CLI::App app{"trajbench: benchmark for traffic-scene prediction"};
  app.require_subcommand(1);
  int exit_code = 0;
  CLI::App* version = app.add_subcommand("version", "Print the trajbench version");
  version->callback([] { std::cout << "trajbench " << TRAJBENCH_VERSION << "\n"; });
  AddPolyCommand(app, exit_code);
  AddDemoCommand(app, exit_code);
  AddSynthCommand(app, exit_code);
  AddInspectCommand(app, exit_code);
  AddImportCommand(app, exit_code);
  AddScoreCommand(app, exit_code);
  AddEvalCommand(app, exit_code);
  AddAnalyzeCommand(app, exit_code);
  AddServeCommand(app, exit_code);
  AddAdminCommand(app, exit_code);
  AddSubmitCommand(app, exit_code);
  AddStatusCommand(app, exit_code);
  AddLeaderboardCommand(app, exit_code);
  AddRemoteEvalCommand(app, exit_code);
  AddScoreRemoteCommand(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return exit_code;
}

}  // namespace trajbench::cli
