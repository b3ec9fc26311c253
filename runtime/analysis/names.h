// The names an analysis is given: checked against the listing, with a
// suggestion for a misspelt one.
//
//   inputs (linearize, bode) and free names (trim): data values, the names
//     --set takes (PARAM, CONST, INCON, or a name the listing reads but
//     never sets);
//   outputs: any variable of the listing (states, data, computed values,
//     TIME by the listing's name for it).
// The translator's own names (ZZ...) are never offered.
#pragma once

#include <string>
#include <vector>

#include "lang/sema.h"

namespace intgrl::analysis {

enum class NameRole { Input, Output };

// The empty string if `name` can play `role`, else why not, with "did you
// mean" when a name of that role is close (lang/suggest.h).
std::string CheckName(const lang::CheckedModel& model, const std::string& name, NameRole role);

// "; did you mean X?" for the closest of `candidates` (lang/suggest.h), or "".
std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates);

// The names of the listing that can play `role`, in symbol order.
std::vector<std::string> NamesFor(const lang::CheckedModel& model, NameRole role);

}  // namespace intgrl::analysis
