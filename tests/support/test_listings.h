// Small listings with closed-form solutions, shared by the tests of the
// integration methods.
#pragma once

namespace intgrl::testing {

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
