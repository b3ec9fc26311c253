// The intgrl command line: run, check and dump CSMP / DSL/VS listings.
//
// Exit status (sysexits.h style, as clox and Wren use):
//   0  success            64  usage error (bad command line)
//   65 the listing has errors (nothing was run, or a run could not start)
//   66 the listing cannot be read
//   70 a run failed part-way (output written until then is kept)
//   74 an output file cannot be written
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "runtime/intgrl.h"

namespace {

constexpr int kExitUsage = 64;
constexpr int kExitDataError = 65;
constexpr int kExitNoInput = 66;
constexpr int kExitRuntime = 70;
constexpr int kExitIoError = 74;

struct CommonArgs {
  std::string file;
  std::string dialect = "auto";
  bool cols72 = false;
};

void AddCommon(CLI::App& cmd, CommonArgs& args) {
  cmd.add_option("file", args.file, "the listing (a CSMP III or DSL/VS deck)")->required();
  cmd.add_option("--dialect", args.dialect,
                 "auto (DSL/VS if the deck has DERIVATIVE), csmp3 or dslvs")
      ->check(CLI::IsMember({"auto", "csmp3", "dslvs"}));
  cmd.add_flag("--cols72", args.cols72, "ignore columns 73-80 of every card (sequence numbers)");
}

intgrl::lang::Dialect ParseDialect(const std::string& s) {
  if (s == "csmp3") return intgrl::lang::Dialect::Csmp3;
  if (s == "dslvs") return intgrl::lang::Dialect::DslVs;
  return intgrl::lang::Dialect::Auto;
}

// Parses NAME=VALUE; false if it is not of that form.
bool ParseSetting(const std::string& text, std::string& name, double& value) {
  std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  name = text.substr(0, eq);
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  std::string number = text.substr(eq + 1);
  char* end = nullptr;
  value = std::strtod(number.c_str(), &end);
  return !number.empty() && end != nullptr && *end == '\0';
}

// Loads the listing and prints its diagnostics; returns an exit status, or -1 if loaded.
int Load(intgrl::Interpreter& in, const std::string& file) {
  bool ok = in.LoadFile(file);
  std::cerr << in.RenderDiagnostics();
  if (ok) return -1;
  return in.file_unreadable() ? kExitNoInput : kExitDataError;
}

intgrl::Options MakeOptions(const CommonArgs& args) {
  intgrl::Options o;
  o.dialect = ParseDialect(args.dialect);
  o.truncate_at_72 = args.cols72;
  return o;
}

int Run(const CommonArgs& args, const std::vector<std::string>& settings, const std::string& method,
        const std::string& csv_path, bool quiet, bool stats) {
  intgrl::Options options = MakeOptions(args);
  for (const std::string& s : settings) {
    std::string name;
    double value = 0.0;
    if (!ParseSetting(s, name, value)) {
      std::cerr << "intgrl: --set wants NAME=VALUE with a number, not '" << s << "'\n";
      return kExitUsage;
    }
    options.overrides[name] = value;
  }
  options.method = method;
  for (char& c : options.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  intgrl::Interpreter in(options);
  if (int status = Load(in, args.file); status >= 0) return status;

  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "intgrl: cannot write " << csv_path << "\n";
      return kExitIoError;
    }
  }
  intgrl::runtime::ObserverList observers;
  intgrl::runtime::PrintTableWriter table(std::cout);
  intgrl::runtime::CsvWriter csv_writer(csv, in.listing().runs.size() > 1);
  if (!quiet) observers.Add(&table);
  if (csv.is_open()) observers.Add(&csv_writer);

  std::size_t before = in.diagnostics().all().size();
  intgrl::runtime::RunStats run_stats;
  intgrl::runtime::RunStatus status = in.Run(observers, &run_stats);
  std::cout.flush();
  const auto& all = in.diagnostics().all();
  for (std::size_t i = before; i < all.size(); ++i) std::cerr << intgrl::lang::Render(all[i], in.sources());
  if (stats) {
    std::cerr << "runs " << run_stats.runs << ", steps " << run_stats.steps
              << ", derivative evaluations " << run_stats.evaluations << "\n";
  }
  if (csv.is_open() && !csv) {
    std::cerr << "intgrl: error writing " << csv_path << "\n";
    return kExitIoError;
  }
  switch (status) {
    case intgrl::runtime::RunStatus::Ok: return 0;
    case intgrl::runtime::RunStatus::InputError: return kExitDataError;
    case intgrl::runtime::RunStatus::RuntimeError: return kExitRuntime;
  }
  return kExitRuntime;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"intgrl: an interpreter for IBM CSMP III and DSL/VS simulation listings"};
  app.set_version_flag("--version", "intgrl 0.1");
  app.require_subcommand(1);

  CommonArgs run_args;
  std::vector<std::string> settings;
  std::string method, csv_path;
  bool quiet = false, stats = false;
  CLI::App* run = app.add_subcommand("run", "run a listing and print its PRINT table");
  AddCommon(*run, run_args);
  run->add_option("--set", settings, "NAME=VALUE: override a CONST/PARAM/INCON or timer value "
                                     "(FINTIM, DELT, PRDEL, OUTDEL, DELMIN, DELMAX); repeatable");
  run->add_option("--method", method, "integration method, replacing the METHOD card (RECT, RKSFX, RK5)");
  run->add_option("--csv", csv_path, "write TIME and every PRINT/SAVE/OUTPUT variable to this CSV file");
  run->add_flag("--quiet", quiet, "do not print the PRINT table");
  run->add_flag("--stats", stats, "print step and evaluation counts on stderr");

  CommonArgs check_args;
  CLI::App* check = app.add_subcommand("check", "parse and check a listing without running it");
  AddCommon(*check, check_args);

  CommonArgs dump_args;
  bool sorted = false;
  CLI::App* dump = app.add_subcommand("dump", "show a stage of the pipeline");
  AddCommon(*dump, dump_args);
  dump->add_flag("--sorted", sorted, "the statements of each segment in the order they run");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitUsage;
  }

  if (*run) return Run(run_args, settings, method, csv_path, quiet, stats);
  if (*check) {
    intgrl::Interpreter in(MakeOptions(check_args));
    int status = Load(in, check_args.file);
    return status >= 0 ? status : 0;
  }
  intgrl::Interpreter in(MakeOptions(dump_args));
  if (int status = Load(in, dump_args.file); status >= 0) return status;
  if (!sorted) {
    std::cerr << "intgrl dump: say what to dump (--sorted)\n";
    return kExitUsage;
  }
  std::cout << in.DumpSorted();
  return 0;
}
