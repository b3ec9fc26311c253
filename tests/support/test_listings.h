// Small listings with closed-form solutions, shared by the tests of the
// integration methods.
#pragma once

#include <sstream>
#include <string>

namespace intgrl::testing {

// A fragment of a listing made whole: an END card after its last card
// (before a STOP, if it has one) unless a run card (END, CONTINUE) ends it
// already, so that a test of the parser or the checker sees only the
// diagnostics it is about, not W1019 for the missing END; and with the END,
// a TIMER card giving FINTIM when the fragment gives none, since a listing
// whose run could not start is refused when it is loaded (E0110).
inline std::string WithEndCard(const std::string& text) {
  std::istringstream in(text);
  std::string line, head, tail;
  bool at_stop = false;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string first, second;
    words >> first >> second;
    // END or CONTINUE alone on its card (a FORTRAN `10 CONTINUE` has its label first).
    if ((first == "END" || first == "CONTINUE") && second.empty()) return text;
    if (first == "STOP") at_stop = true;
    (at_stop ? tail : head) += line + "\n";
  }
  const bool has_timer = text.find("TIMER") != std::string::npos || text.find("CONTRL") != std::string::npos;
  return head + (has_timer ? "" : "TIMER FINTIM=1.\n") + "END\n" + tail;
}

// Y' = -Y, Y(0) = 1: Y = EXP(-TIME). No segment cards: all DYNAMIC (CSMP III).
inline constexpr const char* kDecayListing = R"(TITLE EXPONENTIAL DECAY
Y = INTGRL(1.0, -Y)
TIMER FINTIM=1.0, PRDEL=0.5
PRINT Y
END
STOP
)";

// X'' = -X, X(0) = 1, X'(0) = 0: X = COS(TIME), XDOT = -SIN(TIME).
inline constexpr const char* kOscillatorListing = R"(TITLE LINEAR OSCILLATOR
XDOT = INTGRL(0.0, -X)
X = INTGRL(1.0, XDOT)
TIMER FINTIM=2.0, PRDEL=1.0
PRINT X, XDOT
END
STOP
)";

}  // namespace intgrl::testing
