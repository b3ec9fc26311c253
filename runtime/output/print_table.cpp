// The PRINT table in the CSMP III V1M3 layout A (columns).
//
// From Stenstrom's printouts (csmp-language.md 6.1): a title line, a blank
// line, the TIMER VARIABLES banner, then a header of TIME and the PRINT names
// and one row per PRINT time; TIME with 6 significant digits, variables
// with 5, each column 14 characters wide.
#include <fmt/format.h>

#include "lang/csmp_rules.h"
#include "runtime/common/number_format.h"
#include "runtime/output/output.h"
#include "runtime/output/print_layout.h"

namespace intgrl::runtime {
namespace {

constexpr int kColumnWidth = 14;
constexpr std::size_t kRowLayoutFrom = 10;  // PRINT variables for layout B

// The banner prints the timer values FORTRAN D-style, as CSMP III does.
std::string DFormat(double v) {
  std::string s = FormatFortranE(v, 4);
  std::size_t e = s.find('E');
  if (e != std::string::npos) s[e] = 'D';
  return s;
}

// The names over the banner's timer values, in the listing's names (RENAME):
// each sits in the value's 12-character column, indented as in Stenstrom's
// printouts (2 over the D-format values, 3 over the others).
std::string TimerNamesLine(const lang::SystemNames& names) {
  using lang::SystemName;
  struct Column {
    SystemName name;
    int indent;
  };
  constexpr Column kColumns[] = {{SystemName::Delt, 2},   {SystemName::Delmin, 2},
                                 {SystemName::Fintim, 3}, {SystemName::Prdel, 3},
                                 {SystemName::Outdel, 3}, {SystemName::Delmax, 3}};
  std::string line = " ";
  for (const Column& c : kColumns) {
    line += fmt::format("{:<{}}{:<{}}", "", c.indent, lang::NameOf(names, c.name), 12 - c.indent);
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

// The run's heading when the listing makes more than one: its number, and
// for a family member the variable's value, as GD-PORT's page headings show
// it (csmp-language.md 2.7); a continued or rerun run says so. A family
// that --set made one run still says which value it ran with.
std::string RunHeading(const RunHeader& run) {
  if (run.run_count == 1 && !run.family_set) return "";
  std::string h = run.run_count > 1 ? fmt::format("RUN {} OF {}", run.run_number, run.run_count)
                                    : fmt::format("RUN {}", run.run_number);
  if (!run.family_name.empty()) {
    h += fmt::format("    {} = {}{}", run.family_name, FormatCsmp(run.family_value),
                     run.family_set ? " (--set)" : "");
  }
  if (run.continued) h += "    CONTINUED";
  if (run.rerun) h += "    RERUN";
  return h + "\n\n";
}

}  // namespace

void PrintTableWriter::BeginRun(const RunHeader& run) {
  if (run.run_number > 1) out_ << '\n';
  if (!run.title.empty()) out_ << run.title << "\n\n";
  out_ << RunHeading(run);
  const TimerNumbers& t = run.timer.values;
  out_ << fmt::format("TIMER VARIABLES      {:<10}INTEGRATION      START TIME =  {}\n", run.method,
                      FormatCsmp(run.start_time));
  out_ << TimerNamesLine(run.system_names) << '\n';
  // Stenstrom's banner (csmp-language.md 5.1): the D values at columns 2 and
  // 14, FINTIM, PRDEL, OUTDEL and DELMAX from column 28 every 12 columns,
  // each starting under the first letter of its name.
  std::string values = fmt::format(" {:<12}{:<14}{:<12}{:<12}{:<12}{}", DFormat(t.delt),
                                   DFormat(t.delmin), FormatCsmp(t.fintim), FormatCsmp(t.prdel),
                                   FormatCsmp(t.outdel), FormatCsmp(t.delmax));
  out_ << values << "\n\n";
  block_times_.clear();
  block_values_.clear();
  block_written_ = false;
  header_due_ = true;
  header_written_ = false;
}

// Layout A's header of TIME and the PRINT names, written before the first
// row (so that DEBUG dumps made before it come between the banner and the
// table, as in Stenstrom's printouts) and again after a dump.
void PrintTableWriter::WriteHeader(const RunHeader& run) {
  header_due_ = false;
  header_written_ = true;
  if (run.print.empty() || run.print.size() >= kRowLayoutFrom) return;
  std::string header = fmt::format("{:<{}}", run.time_name(), kColumnWidth);
  for (const OutputVariable& v : run.print) header += fmt::format("{:<{}}", v.name, kColumnWidth);
  while (!header.empty() && header.back() == ' ') header.pop_back();
  out_ << header << '\n';
}

// Text between the rows (a CALL DEBUG dump): the rows before it first.
void PrintTableWriter::Text(const RunHeader& run, const std::string& text) {
  if (!block_times_.empty()) WriteRowBlock(run);
  if (header_written_) out_ << '\n';  // set off from the rows above it
  out_ << text;
  header_due_ = true;
}

void PrintTableWriter::Sample(const RunHeader& run, double time, const double* slots,
                              bool print_point, bool) {
  if (!print_point || run.print.empty()) return;
  if (header_due_) WriteHeader(run);
  if (run.print.size() >= kRowLayoutFrom) {
    block_times_.push_back(time);
    std::vector<double> values;
    for (const OutputVariable& v : run.print) values.push_back(slots[v.slot]);
    block_values_.push_back(std::move(values));
    if (block_times_.size() == static_cast<std::size_t>(kRowBlockTimes)) WriteRowBlock(run);
    return;
  }
  std::string row = fmt::format("{:<{}}", FormatCsmp(time, 6), kColumnWidth);
  for (const OutputVariable& v : run.print) {
    row += fmt::format("{:<{}}", FormatCsmp(slots[v.slot]), kColumnWidth);
  }
  while (!row.empty() && row.back() == ' ') row.pop_back();
  out_ << row << '\n';
}

void PrintTableWriter::EndRun(const RunHeader& run) {
  if (!header_written_) WriteHeader(run);  // a run that wrote no row
  if (!block_times_.empty()) WriteRowBlock(run);
}

void PrintTableWriter::WriteRowBlock(const RunHeader& run) {
  std::vector<std::string> names;
  for (const OutputVariable& v : run.print) names.push_back(v.name);
  if (block_written_) out_ << '\n';
  out_ << FormatRowBlock(names, block_times_, block_values_, run.time_name());
  block_times_.clear();
  block_values_.clear();
  block_written_ = true;
}

}  // namespace intgrl::runtime
