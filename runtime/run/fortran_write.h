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

// The edit descriptors, for the tests: Iw.m (m -1: none), Fw.d, Ew.d (or
// Dw.d with letter D), Gw.d, and the list-directed REAL and INTEGER.
std::string EditI(double v, int width, int min_digits);
std::string EditF(double x, int width, int decimals);
std::string EditE(double x, int width, int digits, char letter = 'E');
std::string EditG(double x, int width, int digits);
std::string ListReal(double x);
std::string ListInteger(double v);

}  // namespace intgrl::runtime
