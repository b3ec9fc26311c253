#include "runtime/cli/check_command.h"

#include <cctype>
#include <iostream>

#include "runtime/cli/common_options.h"
#include "runtime/cli/exit_codes.h"

namespace intgrl::cli {
namespace {

class CheckCommand : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* check = app.add_subcommand("check", "parse and check a listing without running it; "
                                                  "prints ok when it may be run");
    AddCommon(*check, args_);
    AddWerror(*check, args_);
    check->add_option("--set", settings_, "NAME=VALUE: check that run would take it, as for run; repeatable")
        ->allow_extra_args(false);
    check->add_option("--method", method_, "check this integration method as run would take it");
    check->add_flag("--quiet", quiet_, "print nothing on success (the exit status says it)");
    return check;
  }
  int Execute() override {
    LoadOptions load = MakeLoadOptions(args_);
    if (!ParseSettings(settings_, load.set)) return kExitUsage;
    load.method = method_;
    for (char& c : load.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (!CheckMethodOption(load.method)) return kExitUsage;
    int status = kExitOk;
    Load(args_.file, load, status);
    if (status == kExitOk && !quiet_) std::cout << "ok\n";
    return status;
  }

 private:
  CommonArgs args_;
  std::vector<std::string> settings_;
  std::string method_;
  bool quiet_ = false;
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
