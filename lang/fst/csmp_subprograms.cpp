// FORTRAN after STOP in CSMP III and DSL/VS listings (csmp_subprograms.h).
#include "lang/fst/csmp_subprograms.h"

#include <cctype>

#include "lang/fst/fortran.h"
#include "lang/fst/inline_calls.h"

namespace intgrl::lang::fst {

std::uint32_t StopLine(const SourceFile& file) {
  for (std::uint32_t n = 1; n <= file.line_count(); ++n) {
    std::string squeezed;
    std::string_view line = file.line(n);
    if (!line.empty() && line[0] == '*') continue;  // a CSMP comment
    for (char c : line) {
      if (c != ' ' && c != '\t' && c != '\r') squeezed += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    if (squeezed == "STOP") return n;
  }
  return 0;
}

void AddCsmpSubprograms(Listing& listing, const SourceFile& file, DiagnosticSink& diags,
                        std::vector<OutputStatement>& writes) {
  std::uint32_t stop = StopLine(file);
  if (stop == 0) return;
  FstSetup setup;
  setup.subprograms = ParseFortran(file, stop + 1, diags, writes);
  // Without subprograms a CALL is left to the checker, which refuses it (E1009).
  if (!setup.subprograms.empty()) InlineCalls(listing, setup, {}, diags);
}

}  // namespace intgrl::lang::fst
