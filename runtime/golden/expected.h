// What an expected file says a listing's runs print: for each run, rows of
// a TIME and the values of named variables at that time.
//
// Both expected forms read into this: a printout (runtime/golden/
// printout_reader.h), whose values carry the precision they were printed
// to, and a CSV as `intgrl run --csv` writes it (runtime/golden/
// csv_reader.h), whose values are full precision. Only what the file holds
// is compared, so a printout cut short checks the rows it has.
#pragma once

#include <string>
#include <vector>

#include "runtime/golden/printed_number.h"

namespace intgrl::golden {

struct ExpectedValue {
  std::string name;
  PrintedNumber number;
};

struct ExpectedRow {
  PrintedNumber time;
  std::vector<ExpectedValue> values;
  int line = 0;  // of the file, 1-based: where the row (layout B: the TIME row) is
};

struct ExpectedRun {
  std::vector<ExpectedRow> rows;
};

struct Expected {
  std::vector<ExpectedRun> runs;
  bool full_precision = false;  // CSV: values are not rounded to a printed digit
  // The names the file gives values for, in first-seen order.
  std::vector<std::string> Names() const;
  std::size_t ValueCount() const;
};

// Reading an expected file: what it holds, and what could not be read
// ("line 12: ..."); a file with errors is not compared.
struct ExpectedRead {
  Expected expected;
  std::vector<std::string> errors;
};

}  // namespace intgrl::golden
