// The intgrl command line: one subcommand per file (command.h); the exit
// statuses are in exit_codes.h.
#include <iostream>
#include <memory>
#include <vector>

#include <CLI/CLI.hpp>

#include "runtime/cli/bode_command.h"
#include "runtime/cli/check_command.h"
#include "runtime/cli/exit_codes.h"
#include "runtime/cli/graph_command.h"
#include "runtime/cli/huge_pages.h"
#include "runtime/cli/linearize_command.h"
#include "runtime/cli/run_command.h"
#include "runtime/cli/test_command.h"
#include "runtime/cli/sweep_command.h"
#include "runtime/cli/trim_command.h"
#include "runtime/cli/usage_hint.h"

int main(int argc, char** argv) {
  using namespace intgrl::cli;
  UseHugePagesForTheHeap();
  CLI::App app{"intgrl: an interpreter for IBM CSMP III and DSL/VS simulation listings"};
  app.set_version_flag("--version", "intgrl 0.1");
  app.require_subcommand(1);

  std::vector<std::unique_ptr<Command>> commands;
  commands.push_back(MakeRunCommand());
  commands.push_back(MakePlotCommand());
  commands.push_back(MakeCheckCommand());
  commands.push_back(MakeDumpCommand());
  commands.push_back(MakeTestCommand());
  commands.push_back(MakeSweepCommand());
  commands.push_back(MakeMergeCommand());
  commands.push_back(MakeLinearizeCommand());
  commands.push_back(MakeBodeCommand());
  commands.push_back(MakeTrimCommand());
  commands.push_back(MakeGraphCommand());

  std::vector<CLI::App*> subcommands;
  for (const auto& command : commands) subcommands.push_back(command->Register(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    std::cerr << UsageHint(app, e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (*subcommands[i]) return commands[i]->Execute();
  }
  return kExitUsage;
}
