// Reading a printout: the PRINT tables of a listing's runs as they were
// printed, or transcribed from a scan, into expected values.
//
// What is read (csmp-language.md 6.1): layout A, a header line `TIME NAME
// NAME ...` followed by rows of a time and one value per name; layout B
// (10 or more variables), blocks of a `TIME t1 t2 ...` row and then one row
// per variable, `NAME v1 v2 ...`. Column 1 holds FORTRAN carriage control
// (`1` new page, `0` double space, `-` triple space, blank, `+` overprint)
// when the file was printed with it: when every line starts with one of
// those characters and a header line starts after it. An overprinted line
// repeats what is under it and is skipped.
//
// Everything else is text and is skipped: titles, page headers, the run
// heading, the timer banner, DEBUG dumps, print-plots, RANGE tables. A text
// line ends a table; the next header starts another, so a table continued
// over pages (a header on every page) reads as one. A table that starts at
// a time not later than the table before it ended starts the next run, unless
// its names are new to the run (a table printed after the run, as OUTPUT
// with 6 to 55 names makes); intgrl's `RUN n OF m` heading always does. Only the rows present are
// expected, so a printout cut short (a scanned page that stops at TIME 56)
// checks what it has.
#pragma once

#include <string>

#include "runtime/golden/expected.h"

namespace intgrl::golden {

// `time_name` is the listing's name for TIME (RENAME TIME=DISP: DISP).
ExpectedRead ReadPrintout(const std::string& text, const std::string& time_name = "TIME");

}  // namespace intgrl::golden
