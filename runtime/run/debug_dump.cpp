// CALL DEBUG's dumps in the layout of Stenstrom's CSMP III V1M3 printouts
// (csmp-language.md 6.3, ex. 6 and 7):
//
//   DEBUG    1   OUTPUT    1    KEEP 0    DELT  5.0000D-02    TIME 0.0
//      PARAMETERS
//         F      2.0000   FR     .50000   ...                 (5 pairs a line)
//      INTEGRATOR VARIABLES
//   LOCATION   OUTPUTS            DERIVATIVES          INITIAL CONDITIONS
//      1    X1     1500.0       ZZ1000    492.50       ICX1    1500.0
//      OUTPUT VARIABLES
//         FT1    2.5000   FT2    2.5000 ...
//
// The spec copies one header and a few lines, so some details are chosen
// here, each the most plausible reading:
//  * DEBUG n is the dump's number (1 .. N) and OUTPUT m the number of the
//    output point the evaluation leads to (1 at TIME 0): both are 1 in the
//    only header shown. [INF]
//  * DELT prints as the banner does (1PD10.4); TIME, double precision too,
//    the same way, except that zero prints 0.0 as in the printout. [INF]
//  * "Alphabetical" is taken in EBCDIC order, the S/360's: letters before
//    digits, so XA comes before X1; the elements of an array in index order.
//  * PARAMETERS: the PARAM, CONST and INCON names (Stenstrom calls the three
//    cards identical), PI, and the names never set, which message 130 calls
//    parameters set to zero. OUTPUT VARIABLES: every other variable a
//    statement sets (macro locals ZZnnnn included, DEBUG's and RERUN's
//    flags left out).
//  * A derivative or initial condition that is an expression, not a name,
//    gets a generated name ZZ1000, ZZ1001, ... (one no variable has).
//  * The transcribed spacing of a name/value pair is irregular; a pair is
//    the name in 6 columns and the value right-aligned in 7 (longer values
//    push on), then 3 blanks, which gives four of its five pairs exactly.
#include "runtime/run/debug_dump.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "runtime/common/number_format.h"
#include "runtime/run/fortran_write.h"

namespace intgrl::runtime {
namespace {

constexpr int kPairsPerLine = 5;

// The EBCDIC collating rank of a character of a name: '(' first, then the
// letters, then the digits.
int EbcdicRank(char c) {
  if (std::isalpha(static_cast<unsigned char>(c))) return 100 + (c - 'A');
  if (std::isdigit(static_cast<unsigned char>(c))) return 200 + (c - '0');
  return static_cast<unsigned char>(c);
}

// Names in EBCDIC order; the elements of an array, "A(2)" before "A(10)",
// by their subscript.
bool EbcdicLess(const std::string& a, const std::string& b) {
  std::size_t pa = a.find('('), pb = b.find('(');
  std::string base_a = a.substr(0, pa), base_b = b.substr(0, pb);
  if (base_a != base_b) {
    return std::lexicographical_compare(base_a.begin(), base_a.end(), base_b.begin(), base_b.end(),
                                        [](char x, char y) { return EbcdicRank(x) < EbcdicRank(y); });
  }
  if (pa == std::string::npos || pb == std::string::npos) return pa == std::string::npos && pb != std::string::npos;
  return std::stol(a.substr(pa + 1)) < std::stol(b.substr(pb + 1));
}

void SortEntries(std::vector<DebugEntry>& entries) {
  std::sort(entries.begin(), entries.end(),
            [](const DebugEntry& x, const DebugEntry& y) { return EbcdicLess(x.name, y.name); });
}

// Names for derivatives and ICs that are expressions: ZZ1000 upward,
// skipping the names the model has.
class GeneratedNames {
 public:
  explicit GeneratedNames(const Program& program) : program_(program) {}
  std::string Next() {
    std::string name;
    do {
      name = fmt::format("ZZ{}", next_++);
    } while (program_.find(name) < program_.slot_count);
    return name;
  }

 private:
  const Program& program_;
  int next_ = 1000;
};

DebugEntry Named(const std::string& name, const Program& program) { return {name, program.find(name)}; }

DebugIntegrator IntegratorEntry(const lang::CheckedModel& model, const Program& program,
                                std::uint32_t i, GeneratedNames& names) {
  const lang::Integrator& in = model.integrators[i];
  DebugIntegrator out;
  out.output = Named(model.symbol_name(in.state), program);
  std::string rate = in.rate_symbol >= 0 ? model.symbol_name(in.rate_symbol)
                     : in.derivative != nullptr && in.derivative->kind == lang::ExprKind::Name
                         ? in.derivative->name
                         : names.Next();
  out.derivative = DebugEntry{rate, program.derivative_slot(i)};
  std::string ic = in.ic_symbol >= 0 ? model.symbol_name(in.ic_symbol)
                   : in.ic != nullptr && in.ic->kind == lang::ExprKind::Name ? in.ic->name
                                                                              : names.Next();
  out.ic = DebugEntry{ic, program.ic_slots[i]};
  return out;
}

// PARAMETERS or OUTPUT VARIABLES, or neither (system variables, states,
// the translator's flags).
bool IsParameter(const lang::Symbol& s) {
  return s.kind == lang::SymbolKind::Data || s.kind == lang::SymbolKind::Predefined ||
         (s.kind == lang::SymbolKind::Variable && !s.assigned);
}

bool IsOutput(const lang::Symbol& s, const std::string& name) {
  return s.kind == lang::SymbolKind::Variable && s.assigned && name != lang::kDebugFlag &&
         name != lang::kWriteFlag && name != lang::kRerunFlag && name != lang::kStopFlag;
}

// The value as the PRINT table prints it, in a pair: name in 6, value
// right-aligned in 7.
std::string Pair(const std::string& name, double value) {
  return fmt::format("{:<6}{:>7}", name, FormatCsmp(value));
}

// Name/value pairs, kPairsPerLine a line, indented 6.
std::string PairLines(const std::vector<DebugEntry>& entries, const double* v) {
  std::string out;
  for (std::size_t i = 0; i < entries.size(); i += kPairsPerLine) {
    std::string line = "     ";
    for (std::size_t k = i; k < std::min(entries.size(), i + kPairsPerLine); ++k) {
      line += (k == i ? " " : "   ") + Pair(entries[k].name, v[entries[k].slot]);
    }
    out += line + "\n";
  }
  return out;
}

// A name in a column of `width`, with at least one blank after it.
std::string Column(const std::string& text, std::size_t width) {
  return text.size() < width ? fmt::format("{:<{}}", text, width) : text + " ";
}

std::string IntegratorLines(const std::vector<DebugIntegrator>& integrators, const double* v) {
  std::string out = "   INTEGRATOR VARIABLES\n";
  out += "LOCATION   OUTPUTS            DERIVATIVES          INITIAL CONDITIONS\n";
  for (std::size_t i = 0; i < integrators.size(); ++i) {
    const DebugIntegrator& in = integrators[i];
    std::string line = fmt::format("{:>4}    ", i + 1);
    line += Column(in.output.name, 7) + Column(FormatCsmp(v[in.output.slot]), 13);
    line += Column(in.derivative.name, 10) + Column(FormatCsmp(v[in.derivative.slot]), 13);
    line += Column(in.ic.name, 8) + FormatCsmp(v[in.ic.slot]);
    out += line + "\n";
  }
  return out;
}

// FORTRAN D-style, as the banner prints DELT.
std::string DFormat(double v) {
  std::string s = FormatFortranE(v, 4);
  std::size_t e = s.find('E');
  if (e != std::string::npos) s[e] = 'D';
  return s;
}

}  // namespace

DebugLayout MakeDebugLayout(const lang::CheckedModel& model, const Program& program) {
  DebugLayout layout;
  GeneratedNames names(program);
  for (std::uint32_t i = 0; i < model.integrators.size(); ++i) {
    layout.integrators.push_back(IntegratorEntry(model, program, i, names));
  }
  for (int id = 0; id < static_cast<int>(model.symbols.size()); ++id) {
    const lang::Symbol& s = model.symbols[static_cast<std::size_t>(id)];
    const std::string name = model.symbol_name(id);
    std::uint32_t slot = program.find(name);
    if (slot >= program.slot_count) continue;
    if (IsParameter(s)) layout.parameters.push_back({name, slot});
    if (IsOutput(s, name)) layout.outputs.push_back({name, slot});
  }
  SortEntries(layout.parameters);
  SortEntries(layout.outputs);
  return layout;
}

std::string FormatDebugDump(const DebugLayout& layout, const Program& program,
                            const stdlib::DebugSnapshot& dump, int output) {
  const double* v = dump.slots.data();
  const double time = v[program.system_slot(SystemSlot::Time)];
  // KEEP, DELT and TIME by the listing's names for them (RENAME).
  const lang::SystemNames names = program.system_names();
  std::string out = fmt::format("DEBUG{:>5}   OUTPUT{:>5}    {}{:>2}    {}{:>12}    {} {}\n",
                                dump.number, output, lang::NameOf(names, lang::SystemName::Keep),
                                static_cast<int>(v[program.system_slot(SystemSlot::Keep)]),
                                lang::NameOf(names, lang::SystemName::Delt),
                                DFormat(v[program.system_slot(SystemSlot::Delt)]),
                                lang::NameOf(names, lang::SystemName::Time),
                                time == 0.0 ? std::string("0.0") : DFormat(time));
  out += "   PARAMETERS\n" + PairLines(layout.parameters, v);
  out += IntegratorLines(layout.integrators, v);
  out += "   OUTPUT VARIABLES\n" + PairLines(layout.outputs, v);
  return out + "\n";
}

void DebugDumpWriter::BeginRun(const RunHeader& run) {
  samples_ = 0;
  next_.BeginRun(run);
}

void DebugDumpWriter::Sample(const RunHeader& run, double time, const double* slots,
                             bool print_point, bool save_point) {
  Flush(run);
  ++samples_;
  next_.Sample(run, time, slots, print_point, save_point);
}

void DebugDumpWriter::EndRun(const RunHeader& run) {
  Flush(run);
  next_.EndRun(run);
}

void DebugDumpWriter::Flush(const RunHeader& run) {
  std::vector<stdlib::DebugSnapshot>& dumps = model_.debug_dumps();
  if (dumps.empty()) return;
  for (const stdlib::DebugSnapshot& d : dumps) {
    if (d.output_statement < 0) {
      if (layout_ != nullptr) next_.Text(run, FormatDebugDump(*layout_, model_.program(), d, samples_ + 1));
    } else if (writes_ != nullptr && static_cast<std::size_t>(d.output_statement) < writes_->size()) {
      next_.Text(run, RenderOutputStatement((*writes_)[static_cast<std::size_t>(d.output_statement)], d.slots));
    }
  }
  dumps.clear();
}

}  // namespace intgrl::runtime
