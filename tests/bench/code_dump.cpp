// code_dump: prints a listing's compiled streams before and after
// runtime::Optimize, one instruction a line, with slot names. A tool for
// reading what the optimizer did (docs/performance.md), not a test.
// Usage: code_dump LISTING [initial|ic|step_start|derivative|terminal]
#include <cstdio>
#include <string>

#include "runtime/compile/compile.h"
#include "runtime/api/interpreter.h"

namespace {

using intgrl::runtime::Code;
using intgrl::runtime::Instr;
using intgrl::runtime::Program;

std::string SlotName(const Program& p, std::uint32_t s) {
  if (s >= p.slot_count) return "#" + std::to_string(s);
  if (p.named(s)) return p.slot_name(s);
  if (p.initial_values[s] != 0.0) return std::to_string(p.initial_values[s]);
  return "s" + std::to_string(s);
}

void Dump(const char* title, const std::vector<Instr>& instrs, const Program& p) {
  std::printf("%s: %zu instructions\n", title, instrs.size());
  for (std::size_t i = 0; i < instrs.size(); ++i) {
    const Instr& in = instrs[i];
    std::printf("  %3zu %-12s d=%-8s a=%-8s b=%-8s aux=%u\n", i, intgrl::runtime::OpName(in.op),
                SlotName(p, in.d).c_str(), SlotName(p, in.a).c_str(), SlotName(p, in.b).c_str(),
                static_cast<unsigned>(in.aux));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: code_dump LISTING [stream]\n");
    return 64;
  }
  intgrl::Interpreter in;
  if (!in.LoadFile(argv[1])) {
    std::fputs(in.RenderDiagnostics().c_str(), stderr);
    return 65;
  }
  const Program& p = in.program();
  std::string which = argc > 2 ? argv[2] : "derivative";
  const Code& code = which == "initial"      ? p.initial
                     : which == "ic"         ? p.ic
                     : which == "step_start" ? p.step_start
                     : which == "terminal"   ? p.terminal
                                             : p.derivative;
  Dump("compiled (Code::instrs)", code.instrs, p);
  Dump("optimized (Code::run)", code.run, p);
  return 0;
}
