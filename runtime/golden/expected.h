// What an expected file says a listing's runs print: tables of rows, each
// row a TIME and the values of named variables at that time, each table
// belonging to a run.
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

// Rows of one run in increasing time: a PRINT table (or one page or block
// of it), or a table printed after the run (OUTPUT with 6 to 55 names).
struct ExpectedTable {
  int run = 1;  // 1-based: the k-th run the listing makes
  std::vector<ExpectedRow> rows;
};

struct Expected {
  std::vector<ExpectedTable> tables;  // in file order; runs do not decrease
  int RunCount() const { return tables.empty() ? 0 : tables.back().run; }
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
