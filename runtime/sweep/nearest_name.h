// "; did you mean X?" for a name a sweep option or metric gives that the
// listing does not have. (The same rule as --set's: an edit distance of 1 up
// to 5 characters, a third of the length beyond; a swap of neighbours is one
// edit.)
#pragma once

#include <string>
#include <vector>

namespace intgrl::sweep {

std::string DidYouMean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace intgrl::sweep
