// Reading an expected CSV, as `intgrl run --csv` writes it: a header of
// TIME (by the listing's name for it) and the variables, with a RUN column
// first when the listing makes more than one run, then one row per output
// point with values in shortest round-trip form (runtime/output.h,
// CsvWriter). The values are full precision: they are compared with a
// relative tolerance, not to a printed digit.
#pragma once

#include <string>

#include "runtime/golden/expected.h"

namespace intgrl::golden {

ExpectedRead ReadExpectedCsv(const std::string& text, const std::string& time_name = "TIME");

}  // namespace intgrl::golden
