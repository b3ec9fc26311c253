// FST's RES.DAT table: what `intgrl run` prints for an FST listing.
//
// Per run (the first, then each rerun set): a header block of `*` lines
// naming the run and the title, a line of the PRINT names after TIME, and
// one row per print time. The first row stands at STTIME and holds only
// what FST 3.00 calls the "initially known" values (PARAM, INCON and CONST
// names and variables of INITIAL; `-` for the others); then a row at
// STTIME and one per PRDEL with the others (`-` for the initially known:
// FST prints those once). Values are printed as FORTRAN's 1PG12.5 (TIME
// as 1PG14.6), five significant digits. IPFORM 5 separates the fields by
// tabs, IPFORM 4 by a blank; the initially known columns come first; IPFORM 6 (two columns: TIME and one variable,
// a block per variable) is written after the run. Each run's table ends
// with four blank lines, as in FST's file.
#pragma once

#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "runtime/output/output.h"

namespace intgrl::runtime {

class ResDatWriter : public Observer {
 public:
  // `known`: the names FST prints in the first row.
  ResDatWriter(std::ostream& out, int ipform, std::set<std::string> known)
      : out_(out), ipform_(ipform), known_(std::move(known)) {}
  void BeginRun(const RunHeader& run) override;
  void Sample(const RunHeader& run, double time, const double* slots, bool print_point,
              bool save_point) override;
  void EndRun(const RunHeader& run) override;

 private:
  void WriteHeader(const RunHeader& run);
  void WriteRow(double time, const std::vector<std::string>& fields);
  std::string Separator() const { return ipform_ == 4 ? " " : "\t"; }

  std::ostream& out_;
  int ipform_;
  std::set<std::string> known_;
  int set_ = 0;               // 0 for the first run, then the rerun set
  bool first_row_ = true;     // the run's next print row is its first
  // The PRINT variables in FST's column order: the initially known ones
  // first (FST's OUTDAT adds a column when a name is first output, and the
  // first row outputs only those), then the others, each in PRINT order.
  std::vector<OutputVariable> columns_;
  // IPFORM 6: the rows kept until the run ends.
  std::vector<double> times_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace intgrl::runtime
