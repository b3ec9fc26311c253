// RANGE cards: the minimum and maximum of each variable over the run and the
// times they occur, printed at the end of the run in GD-PORT's layout
// (csmp-language.md 6.2):
//
//   PROBLEM DURATION  0.0000E+00 TO  1.0000E+01
//   VARIABLE        MINIMUM         TIME      MAXIMUM         TIME
//   X           -1.0000E+00  4.7124E+00   1.0000E+00  1.5708E+00
//
// numbers in FORTRAN 1PE11.4, each after two blanks. The values are looked
// at every output point (PRINT and OUTDEL times), so an extremum between
// two of them is seen at the nearer point; the first time of a tie is kept.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "runtime/output/output.h"

namespace intgrl::runtime {

struct Program;

struct RangeEntry {
  std::string name;
  std::uint32_t slot = 0;
  bool seen = false;
  double min = 0.0, min_time = 0.0;
  double max = 0.0, max_time = 0.0;
};

// FORTRAN 1PE11.4: " 1.5708E+00".
std::string FormatE11_4(double v);

// `time_name` heads the two TIME columns (another name after RENAME).
std::string FormatRangeTable(double t0, double t1, const std::vector<RangeEntry>& entries,
                             const std::string& time_name = "TIME");

class RangeTable : public Observer {
 public:
  // `names[i]`: the RANGE card names in force for the model's run
  // specification i, each once, in card order.
  RangeTable(std::vector<std::vector<std::string>> names, const Program& program, std::ostream& out)
      : names_(std::move(names)), program_(program), out_(out) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;

  // This run's (or the last run's) entries, for tests.
  const std::vector<RangeEntry>& entries() const { return entries_; }

 private:
  std::vector<std::vector<std::string>> names_;
  const Program& program_;
  std::ostream& out_;
  std::vector<RangeEntry> entries_;
  bool any_ = false;
  double t0_ = 0.0, t1_ = 0.0;
};

}  // namespace intgrl::runtime
