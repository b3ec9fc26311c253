// Probes: expressions from the command line compiled into the model.
//
// `intgrl trim --target EXPR=0` needs the value of an expression over the
// model's variables at a point of a run. Rather than a second evaluator for
// expressions, each one becomes a statement `ZZTnnn = EXPR` appended to the
// section evaluated at every derivative evaluation (DERIVATIVE, or DYNAMIC
// where it plays that part), so the checker resolves its names, the sorter
// orders it after what it reads and the compiler gives it a slot; its
// diagnostics point into a source file of its own that holds the text the
// user typed, with a caret under the offending characters.
#pragma once

#include <string>
#include <vector>

#include "lang/ast.h"
#include "lang/diagnostic.h"
#include "lang/source.h"

namespace intgrl::lang {

// One expression to compile in: `name` is where the listing's variable for
// it is (a translator name, ZZT001 ...), `file_id` the source file holding
// the expression's text.
struct Probe {
  std::string name;
  std::uint32_t file_id = 0;
};

// The translator name of probe k (0-based): ZZT001, ZZT002, ...
std::string ProbeName(std::size_t k);

// Parses `probe`'s expression and appends `name = expression` to the
// listing's derivative section. False, with diagnostics, if the text is not
// an expression.
bool AddProbe(Listing& listing, const Probe& probe, const SourceManager& sources, DiagnosticSink& diags);

}  // namespace intgrl::lang
