// FST's RES.DAT table (res_dat_writer.h).
#include "runtime/output/res_dat_writer.h"

#include "runtime/run/fortran_write.h"

namespace intgrl::runtime {
namespace {

constexpr int kValueWidth = 12, kValueDigits = 5;  // 1PG12.5
constexpr int kTimeWidth = 14, kTimeDigits = 6;    // 1PG14.6
const char* const kMissing = "       -    ";

// FST writes RES.DAT's numbers with 1PGw.d (fortran_write.h).
std::string Fortran1PG(double x, int width, int digits) { return EditG(x, width, digits, 1); }

}  // namespace

void ResDatWriter::BeginRun(const RunHeader& run) {
  columns_.clear();
  for (const OutputVariable& v : run.print) {
    if (known_.contains(v.name)) columns_.push_back(v);
  }
  for (const OutputVariable& v : run.print) {
    if (!known_.contains(v.name)) columns_.push_back(v);
  }
  first_row_ = true;
  times_.clear();
  rows_.clear();
  WriteHeader(run);
}

void ResDatWriter::WriteHeader(const RunHeader& run) {
  out_ << "*----------------------------------------------------------------------------\n";
  if (set_ == 0) {
    out_ << "* Output table number  :  0 (=first output table)\n";
  } else {
    char line[64];
    std::snprintf(line, sizeof line, "* Output from rerun set: %4d\n", set_);
    out_ << line;
  }
  out_ << "* Output table format  : Spreadsheet output\n";
  out_ << "* Simulation results\n";
  out_ << "* " << run.title << "\n";
  out_ << " \n";
  if (ipform_ != 6) {
    out_ << run.time_name();
    for (const OutputVariable& v : columns_) out_ << Separator() << v.name;
    out_ << "\n \n";
  }
}

void ResDatWriter::WriteRow(double time, const std::vector<std::string>& fields) {
  if (ipform_ == 6) {
    times_.push_back(time);
    rows_.push_back(fields);
    return;
  }
  out_ << Fortran1PG(time, kTimeWidth, kTimeDigits);
  for (const std::string& f : fields) out_ << Separator() << f;
  out_ << "\n";
}

void ResDatWriter::Sample(const RunHeader&, double time, const double* slots, bool print_point, bool) {
  if (!print_point) return;
  std::vector<std::string> fields;
  if (first_row_) {
    first_row_ = false;
    for (const OutputVariable& v : columns_) {
      fields.push_back(known_.contains(v.name) ? Fortran1PG(slots[v.slot], kValueWidth, kValueDigits) : kMissing);
    }
    WriteRow(time, fields);
    fields.clear();
  }
  for (const OutputVariable& v : columns_) {
    fields.push_back(known_.contains(v.name) ? kMissing : Fortran1PG(slots[v.slot], kValueWidth, kValueDigits));
  }
  WriteRow(time, fields);
}

void ResDatWriter::EndRun(const RunHeader&) {
  if (ipform_ == 6) {
    for (std::size_t j = 0; j < columns_.size(); ++j) {
      out_ << "TIME\t" << columns_[j].name << "\n \n";
      for (std::size_t k = 0; k < times_.size(); ++k) {
        out_ << Fortran1PG(times_[k], kTimeWidth, kTimeDigits) << "\t" << rows_[k][j] << "\n";
      }
      out_ << "\n";
    }
  }
  out_ << "\n\n\n\n";
  out_.flush();
  ++set_;
}

}  // namespace intgrl::runtime
