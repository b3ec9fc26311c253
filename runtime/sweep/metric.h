// --metric NAME=REDUCER(expression): one number per run, computed from the
// run's output points (reducer.h says what each reducer computes;
// metric_expr.h what an expression may say).
//
//   --metric MAXE=max(abs(THE))        --metric TS=cross(TH, 0.95*0.2)
//   --metric E1=at(1.0, THE)           --metric IAE=integral(abs(THE))
//
// The text after NAME= is parsed whole by the listing's expression parser,
// so REDUCER(...) is a call there: at's T and cross's level are expressions
// that read no variable (0.95*THMAX is refused: THMAX is a variable).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lang/diagnostic.h"
#include "lang/source.h"
#include "intgrl/diagnostic.h"
#include "intgrl/model.h"
#include "runtime/sweep/metric_expr.h"
#include "runtime/sweep/reducer.h"

namespace intgrl::sweep {

struct Metric {
  std::string name;  // the results column, upper case
  ReducerKind reducer = ReducerKind::Max;
  double constant = 0.0;  // at's T, cross's level
  MetricExpr expression;
};

// Parses every --metric text. Each is read as a source file named
// "--metric", so that its diagnostics have a column and a caret; they are
// rendered into `messages`. Empty if any is wrong; `taken` are the column
// names the metrics may not reuse (RUN, the swept names).
std::optional<std::vector<Metric>> ParseMetrics(const std::vector<std::string>& texts,
                                                const std::vector<std::string>& taken, const Model& model,
                                                std::string& messages);
// The same, with the diagnostics as data (their rendered text is what
// `messages` gets), each text read as a source file named `source_name`.
std::optional<std::vector<Metric>> ParseMetrics(const std::vector<std::string>& texts,
                                                const std::vector<std::string>& taken, const Model& model,
                                                std::vector<Diagnostic>& diagnostics,
                                                const std::string& source_name = "--metric");

}  // namespace intgrl::sweep
