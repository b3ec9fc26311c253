// The text of an FST WRITE or PRINT statement (lang/fst/output_statement.h)
// with the values it was executed with, as gfortran writes it.
#pragma once

#include <string>
#include <vector>

#include "lang/fst/output_statement.h"

namespace intgrl::runtime {

// The statement's records, each ended by a newline. REAL values are
// rounded to IEEE single first (FST's REAL), INTEGER values are whole
// numbers, LOGICAL values are nonzero for .TRUE.
std::string RenderOutputStatement(const lang::fst::OutputStatement& statement, const std::vector<double>& values);

// The edit descriptors: Iw.m (m -1: none), Fw.d, Ew.d (or Dw.d with letter
// D), Gw.d, and the list-directed REAL and INTEGER. `scale` is 0 or 1: 1P
// (FST's RES.DAT, 1PG12.5) writes E editing's mantissa as d.ddddd, one
// digit more; F editing, which G chooses for 0.1 <= |x| < 10**d, has none.
std::string EditI(double v, int width, int min_digits);
std::string EditF(double x, int width, int decimals);
std::string EditE(double x, int width, int digits, char letter = 'E', int scale = 0);
std::string EditG(double x, int width, int digits, int scale = 0);
std::string ListReal(double x);
std::string ListInteger(double v);

}  // namespace intgrl::runtime
