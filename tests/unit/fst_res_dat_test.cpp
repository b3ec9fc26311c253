// FST's RES.DAT number format (runtime/output/res_dat_writer.h).
//
// The expected strings are cells of FST 3.00's own res.dat for LINGRA
// (../shared/fst-reference/lingra-grass/res_dat_excerpt_run0_days1-28.dat,
// rows of days 1-3), next to the values they print.
#include <cmath>

#include <gtest/gtest.h>

#include "runtime/run/fortran_write.h"

namespace intgrl::runtime {
namespace {

TEST(FstResDat, ValuesAsFortran1PG12_5) {
  EXPECT_EQ(EditG(2.5e-3, 12, 5, 1), " 2.50000E-03");
  EXPECT_EQ(EditG(1989.0, 12, 5, 1), "  1989.0    ");
  EXPECT_EQ(EditG(6.45, 12, 5, 1), "  6.4500    ");
  EXPECT_EQ(EditG(0.9, 12, 5, 1), " 0.90000    ");
  EXPECT_EQ(EditG(0.31733, 12, 5, 1), " 0.31733    ");
  EXPECT_EQ(EditG(7000.0, 12, 5, 1), "  7000.0    ");
  EXPECT_EQ(EditG(0.0, 12, 5, 1), "  0.0000    ");
  EXPECT_EQ(EditG(40.0, 12, 5, 1), "  40.000    ");
  EXPECT_EQ(EditG(200.0, 12, 5, 1), "  200.00    ");
  EXPECT_EQ(EditG(-4.0, 12, 5, 1), " -4.0000    ");
  EXPECT_EQ(EditG(1.60141e-3, 12, 5, 1), " 1.60141E-03");
  EXPECT_EQ(EditG(-8.35390e-2, 12, 5, 1), "-8.35390E-02");
  EXPECT_EQ(EditG(13994.0, 12, 5, 1), "  13994.    ");  // run 0, day 364
  EXPECT_EQ(EditG(-5965.2, 12, 5, 1), " -5965.2    ");
}

TEST(FstResDat, TimeAsFortran1PG14_6) {
  EXPECT_EQ(EditG(1.0, 14, 6, 1), "   1.00000    ");
  EXPECT_EQ(EditG(10.0, 14, 6, 1), "   10.0000    ");
  EXPECT_EQ(EditG(133.0, 14, 6, 1), "   133.000    ");
}

TEST(FstResDat, RoundingDecidesTheDecade) {
  // FORTRAN 90 and later choose F or E after rounding: 99999.7 has no
  // five-digit F form.
  EXPECT_EQ(EditG(99999.7, 12, 5, 1), " 9.99997E+04");  // E editing: 1P, six digits
  EXPECT_EQ(EditG(0.0999996, 12, 5, 1), " 0.10000    ");
  EXPECT_EQ(EditG(123456.0, 12, 5, 1), " 1.23456E+05");
}

// A value that is not finite, as FORTRAN writes it (and FST's RES.DAT): the
// writer shares FST's WRITE editing (runtime/run/fortran_write.h).
TEST(FstResDat, NotFiniteAsFortran) {
  EXPECT_EQ(EditG(INFINITY, 12, 5, 1), "    Infinity");
  EXPECT_EQ(EditG(-INFINITY, 12, 5, 1), "   -Infinity");
  EXPECT_EQ(EditG(NAN, 12, 5, 1), "         NaN");
}

}  // namespace
}  // namespace intgrl::runtime
