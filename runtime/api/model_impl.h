// What a public Model holds (intgrl/model.h): the loaded Interpreter, for
// the writers of this library to reach the specifications they draw from.
#pragma once

#include <string>
#include <vector>

#include "intgrl/model.h"
#include "runtime/api/interpreter.h"

namespace intgrl {

struct Model::Impl {
  explicit Impl(Options options);

  // The specifications a Run with `options` makes its runs from: the
  // load's when it adds no overrides, else `own`, made from the cards with
  // the overrides applied; null (with the reasons in `sink`) if they cannot
  // run.
  const std::vector<runtime::RunSpec>* SpecsFor(const RunOptions& options, lang::DiagnosticSink& sink,
                                                std::vector<runtime::RunSpec>& own) const;
  void SpecsFor(const RunOptions& options, lang::DiagnosticSink& sink) const;
  // Model::Run, with the native code of a sweep's runs and the lane group
  // this run is a lane of (runtime/run/lane_group.h); both may be null.
  RunOutcome Run(const RunOptions& options, Observer& observer, std::shared_ptr<runtime::NativeCode> native,
                 runtime::LaneHook* lanes) const;

  Interpreter in;
  std::string name;
  std::vector<Diagnostic> diagnostics;
  SystemNames system_names;
};

}  // namespace intgrl
