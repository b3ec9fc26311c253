#include "runtime/sweep/merge.h"

namespace intgrl::sweep {

bool MergeResults(const std::vector<std::string>& paths, ResultsFile& merged, std::string& error) {
  merged = ResultsFile{};
  for (std::size_t i = 0; i < paths.size(); ++i) {
    ResultsFile part;
    if (!ReadResults(paths[i], part, error)) return false;
    if (i == 0) {
      merged.header = part.header;
    } else if (part.header != merged.header) {
      error = paths[i] + ": its columns (" + part.header + ") are not those of " + paths[0] + " (" +
              merged.header + "): the files come from different sweeps";
      return false;
    }
    for (auto& [run, line] : part.rows) {
      auto [it, inserted] = merged.rows.emplace(run, line);
      if (!inserted && it->second != line) {
        error = paths[i] + ": RUN " + std::to_string(run) + " differs from the row an earlier file has for it";
        return false;
      }
    }
  }
  return true;
}

}  // namespace intgrl::sweep
