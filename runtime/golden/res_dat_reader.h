// Reading an FST RES.DAT table (docs/fst.md, "RES.DAT") as an expected file:
// NAME.res beside NAME.fst, FST's own output or a part of it.
//
// A header block of `*` lines starts each run's table: `* Output table
// number : 0` is the first run, `* Output from rerun set: n` the run after
// n reruns (run n + 1). A line starting with TIME names the columns (tabs
// between them for IPFORM 5, blanks for IPFORM 4; IPFORM 6 has a TIME line
// per variable); every other line holding something is a row: TIME and a
// cell per column, each cell a number printed with five significant digits
// or `-` (FST's cell for a value not output there), which is not compared.
// Lines of one blank and empty lines are skipped. Only the rows present are
// expected, so an excerpt of FST's file (days 1-28 and 133-140 of a run)
// checks the rows it has; two rows at the same TIME (FST's first row of
// initially known values and the full row after it) are both compared with
// the run's output point there.
#pragma once

#include <string>

#include "runtime/golden/expected.h"

namespace intgrl::golden {

ExpectedRead ReadResDat(const std::string& text, const std::string& time_name = "TIME");

// Whether `path` names a RES.DAT expected file (NAME.res).
bool IsResDatPath(const std::string& path);

}  // namespace intgrl::golden
