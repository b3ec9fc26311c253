// `intgrl merge`: the rows of several results files (the shards of one
// sweep, or a file and its resumed part) in RUN order under their common
// header. Rows are copied as text, so the merged file is byte for byte the
// file one unsharded sweep writes.
#pragma once

#include <string>
#include <vector>

#include "runtime/sweep/results_table.h"

namespace intgrl::sweep {

// False, with `error` set, if a file cannot be read, the headers differ (the
// files come from different sweeps) or one RUN has two different rows.
bool MergeResults(const std::vector<std::string>& paths, ResultsFile& merged, std::string& error);

}  // namespace intgrl::sweep
