// The parameters a listing reports (JSON "parameters", Model::parameters):
// the names on its CONST, PARAM and INCON cards, every run's, and the --set
// names that are not timer values, with their slots.
#pragma once

#include <string>
#include <vector>

#include "lang/ast.h"
#include "runtime/compile/program.h"
#include "runtime/run/observer.h"

namespace intgrl::runtime {

std::vector<OutputVariable> DataVariables(const lang::Listing& listing, const Program& program,
                                          const std::vector<std::string>& set_names);

}  // namespace intgrl::runtime
