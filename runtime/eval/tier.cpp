// The names of the evaluator's tiers (jit.h), for the command line.
#include "runtime/eval/jit.h"

namespace intgrl::runtime {

bool ParseTier(const std::string& text, Tier& tier) {
  if (text == "auto") tier = Tier::Auto;
  else if (text == "jit") tier = Tier::Jit;
  else if (text == "interp") tier = Tier::Interp;
  else return false;
  return true;
}

const char* TierName(Tier tier) {
  switch (tier) {
    case Tier::Auto: return "auto";
    case Tier::Jit: return "jit";
    case Tier::Interp: return "interp";
  }
  return "auto";
}

}  // namespace intgrl::runtime
