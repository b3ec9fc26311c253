// lang's diagnostics as the public interface's data (intgrl/diagnostic.h).
#pragma once

#include <vector>

#include "intgrl/diagnostic.h"
#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::runtime {

Diagnostic ToPublic(const lang::Diagnostic& d, const lang::SourceManager& sources);
// The diagnostics of `sink` from index `first` on.
std::vector<Diagnostic> ToPublic(const lang::DiagnosticSink& sink, const lang::SourceManager& sources,
                                 std::size_t first = 0);

}  // namespace intgrl::runtime
