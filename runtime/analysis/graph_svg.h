// The equation graph drawn as SVG by Graphviz's `dot` (Debian's graphviz).
//
// Graphviz is optional: when no `dot` is on the PATH the SVG is skipped and
// the caller says so; DOT and JSON need nothing. `dot` is started directly
// (posix_spawnp, no shell), fed the DOT text on its standard input and told
// to write the file itself.
#pragma once

#include <string>

namespace intgrl::analysis {

enum class SvgOutcome { Written, NoGraphviz, Failed };

// Draws `dot_text` into `path`; on Failed, `error` says why (dot's exit
// status, or that the file could not be written).
SvgOutcome DrawSvg(const std::string& dot_text, const std::string& path, std::string& error);

}  // namespace intgrl::analysis
