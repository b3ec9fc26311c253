#include "runtime/cli/check_command.h"

#include <iostream>

#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

class CheckCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* check = app.add_subcommand("check", "parse and check a listing without running it");
    AddCommon(*check, args_);
    return check;
  }
  int Execute() override {
    int status = kExitOk;
    Load(args_.file, MakeLoadOptions(args_), status);
    return status;
  }

 private:
  CommonArgs args_;
};

class DumpCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* dump = app.add_subcommand("dump", "show a stage of the pipeline");
    AddCommon(*dump, args_);
    dump->add_flag("--sorted", sorted_, "the statements of each segment in the order they run");
    dump->add_flag("--report", report_, "the translator report: the OUTPUT VARIABLE SEQUENCE");
    return dump;
  }
  int Execute() override {
    int status = kExitOk;
    LoadResult loaded = Load(args_.file, MakeLoadOptions(args_), status);
    if (!loaded) return status;
    if (!sorted_ && !report_) {
      std::cerr << "intgrl dump: say what to dump (--sorted, --report)\n";
      return kExitUsage;
    }
    if (report_) std::cout << loaded.model->TranslatorReport();
    if (sorted_) std::cout << loaded.model->DumpSorted();
    return kExitOk;
  }

 private:
  CommonArgs args_;
  bool sorted_ = false;
  bool report_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeCheckCommand() { return std::make_unique<CheckCommand>(); }
std::unique_ptr<Command> MakeDumpCommand() { return std::make_unique<DumpCommand>(); }

}  // namespace intgrl::cli
