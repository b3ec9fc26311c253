// The operating point: the first run, stopped at TIME T, its slots copied.
#include "runtime/analysis/operating_point.h"

#include <algorithm>
#include <cmath>
#include <csignal>

#include <fmt/format.h>

#include "runtime/common/number_format.h"
#include "runtime/run/run.h"
#include "runtime/run/run_specs.h"

namespace intgrl::analysis {
namespace {

// Keeps a copy of the slots at the output point of the run at `at` and
// then asks the run to stop, through the interrupt flag the run control
// polls before every step (runtime/run_budget.h); the run is also stopped
// at the first output point past `at`, which then has no point.
class PointCapture : public Observer {
 public:
  PointCapture(double at, std::uint32_t slot_count)
      : at_(at), tolerance_(1e-9 * std::max(1.0, std::fabs(at))), slot_count_(slot_count) {}

  void BeginRun(const RunInfo& run) override {
    output_interval_ = std::min(run.timer.values.prdel, run.timer.values.outdel);
  }
  void Sample(const RunInfo&, double time, const double* slots, bool, bool) override {
    if (stop_ != 0) return;
    last_time_ = time;
    if (std::fabs(time - at_) <= tolerance_) {
      captured_ = true;
      time_ = time;
      slots_.assign(slots, slots + slot_count_);
    }
    if (captured_ || time > at_ + tolerance_) stop_ = 1;
  }

  bool captured() const { return captured_; }
  bool stopped_here() const { return stop_ != 0; }
  double time() const { return time_; }
  double last_time() const { return last_time_; }
  double output_interval() const { return output_interval_; }
  std::vector<double>& slots() { return slots_; }
  const volatile std::sig_atomic_t* stop_flag() const { return &stop_; }

 private:
  double at_, tolerance_;
  std::uint32_t slot_count_;
  bool captured_ = false;
  double time_ = 0.0, last_time_ = 0.0, output_interval_ = 0.0;
  std::vector<double> slots_;
  volatile std::sig_atomic_t stop_ = 0;
};

// Copies the run's diagnostics into `diags`, except the message of the stop
// the capture asked for.
void Forward(const lang::DiagnosticSink& from, bool drop_interrupt, lang::DiagnosticSink& diags) {
  for (const lang::Diagnostic& d : from.all()) {
    if (drop_interrupt && d.code == lang::DiagCode::Interrupted) continue;
    diags.report(d.severity, d.code, d.span, d.message).notes = d.notes;
  }
}

}  // namespace

bool FindOperatingPoint(const Interpreter& in, const PointRequest& request, OperatingPoint& point,
                        lang::DiagnosticSink& diags, runtime::RunStatus* status_out) {
  const runtime::Program& program = in.program();
  // The first run only, with the extra values stored after the spec's own
  // data values (the --set values), before INITIAL.
  if (in.run_specs().empty()) return false;
  std::vector<runtime::RunSpec> specs{in.run_specs().front()};
  for (const auto& [name, value] : request.overrides) {
    const std::uint32_t slot = program.find(name);
    if (slot < program.slot_count) specs[0].data.push_back(runtime::SlotValue{slot, runtime::DataValue(program, slot, value)});
  }
  runtime::RunRequest run = in.MakeRequest();
  PointCapture capture(request.at, program.slot_count);
  run.limits.interrupted = capture.stop_flag();
  lang::DiagnosticSink run_diags;
  const runtime::RunStatus status = runtime::RunSpecs(program, specs, run, capture, run_diags);
  const bool stopped_here = status == runtime::RunStatus::Interrupted && capture.stopped_here();
  Forward(run_diags, stopped_here, diags);
  runtime::RunStatus ended = stopped_here ? runtime::RunStatus::Ok : status;
  if (ended == runtime::RunStatus::Ok && !capture.captured()) {
    const std::string& time = program.system_name(runtime::SystemSlot::Time);
    diags.report(lang::DiagCode::PointNotReached, {},
                 fmt::format("the first run has no output point at {0} = {1} (its last one before stopping was "
                             "at {0} = {2}, every {3}): --at takes a time of the run's PRINT/SAVE grid, "
                             "before FINTIM and any FINISH stop (--set PRDEL=... makes a finer grid)",
                             time, runtime::FormatRoundTrip(request.at), runtime::FormatRoundTrip(capture.last_time()),
                             runtime::FormatRoundTrip(capture.output_interval())));
    ended = runtime::RunStatus::RuntimeError;
  }
  if (status_out != nullptr) *status_out = ended;
  if (ended != runtime::RunStatus::Ok) return false;
  point.time = capture.time();
  point.slots = std::move(capture.slots());
  point.tables = specs[0].tables;
  return true;
}

}  // namespace intgrl::analysis
