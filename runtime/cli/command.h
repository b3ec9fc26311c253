// A subcommand of the intgrl command line (run, plot, check, dump, ...).
//
// Each subcommand lives in its own <name>_command.cpp: it adds itself and its
// options to the CLI11 application, and runs once the command line is
// parsed. main.cpp only lists them.
#pragma once

#include <memory>

#include <CLI/CLI.hpp>

namespace intgrl::cli {

class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand and its options to `app`; returns the subcommand.
  virtual CLI::App* Register(CLI::App& app) = 0;
  // Runs the parsed subcommand; returns the exit status (exit_codes.h).
  virtual int Execute() = 0;
};

}  // namespace intgrl::cli
