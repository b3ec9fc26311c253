#include <gtest/gtest.h>
#include "runtime/intgrl.h"
TEST(Smoke, Loads) {
  intgrl::Interpreter in;
  EXPECT_TRUE(in.LoadString("t.csmp", "METHOD RK5\nTIMER FINTIM=1.0, DELT=0.1\nY = INTGRL(1.0, -Y)\nPRINT Y\nEND\nSTOP\n")) << in.RenderDiagnostics();
}
