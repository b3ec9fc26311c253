// "Did you mean ...?": the nearest known name to a misspelt one.
//
// Used wherever a user's name is not one intgrl knows: a variable that is
// never set (message 130), an unknown function, macro, METHOD or card, a
// --set or --method on the command line. The distance is the optimal string
// alignment distance (Levenshtein plus the swap of two neighbours, the most
// common typing slip), compared without regard to case.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace intgrl::lang {

// The edit distance between `a` and `b`, case-insensitive.
int EditDistance(std::string_view a, std::string_view b);

// The largest distance at which a name of `length` characters still counts
// as a slip of another: 1 up to 5 characters, then a third of the length.
int SuggestionDistance(std::size_t length);

// The candidates nearest to `name` within SuggestionDistance (several when
// they tie), in the order given; none if `name` itself is a candidate.
std::vector<std::string> NearestNames(std::string_view name, const std::vector<std::string>& candidates);

// "; did you mean X?", "; did you mean X or Y?", or "" when nothing is near.
std::string DidYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace intgrl::lang
