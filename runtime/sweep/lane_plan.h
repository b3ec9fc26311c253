// Whether a sweep's runs are made in lanes (runtime/run/lane_group.h), and
// how wide.
//
// Lanes are used when a run of the listing steps with a fixed-step
// Runge-Kutta method (RECT, TRAPZ, SIMP, RKSFX, RKSDP, RK5), the JIT is
// there, --tier is not interp and the lane step of its DERIVATIVE can be
// made (no GO TO loop, arrays, blocks with memory, --ibm-float). Otherwise
// the runs are scalar, one at a time per thread, as before, and the plan
// says why.
//
// Whether lanes can be used is decided once per sweep, when it is
// prepared (LanePlanner: the phases compiled natively); the width only when
// it runs, since the width that suits one thread is not the one that suits
// two (LaneWidthFor), and a prepared sweep may be run on any number of
// threads.
#pragma once

#include <memory>
#include <string>

#include "intgrl/model.h"
#include "runtime/eval/jit.h"

namespace intgrl::runtime {
struct MethodInfo;
}

namespace intgrl::sweep {

struct LanePlan {
  int width = 0;  // runs per lane group; 0: no lanes
  // The native code every run shares (the phases and the lane step).
  std::shared_ptr<runtime::NativeCode> native;
  // For --stats: "lanes: 4 runs per lane group (METHOD RK5)", or
  // "lanes: not used: <why>; runs are scalar".
  std::string description;
};

// The lane width of a sweep on `threads` threads: `requested` if it is one
// (> 0), else the CPU's (runtime::HostLaneWidth) on one thread and at most
// 4 on two or more. Measured (docs/performance.md, "Lanes: the sweep
// targets"): on one thread 8-wide AVX-512 groups are a little faster than
// 4-wide ones, but when both cores run AVX-512 code each is slower, and
// 8-wide groups on two threads took 1.5x the CPU of 4-wide ones.
int LaneWidthFor(int requested, int threads);

class LanePlanner {
 public:
  // `requested`: 0 for LaneWidthFor's choice, 1 for no lanes, or a width.
  // Compiles the listing's phases natively when lanes can be used.
  LanePlanner(const Model& model, const RunOptions& base, int requested);

  // The lanes of a sweep on `threads` threads: the lane step of their width
  // is compiled at the first call for that width (NativeCode::LaneStepFor).
  // Safe to call from several threads.
  LanePlan For(int threads) const;

  // The native code the runs share when they are lanes (null: no lanes).
  const std::shared_ptr<runtime::NativeCode>& native() const { return native_; }

 private:
  int requested_ = 0;
  const runtime::MethodInfo* method_ = nullptr;  // null: no lanes
  std::shared_ptr<runtime::NativeCode> native_;
  std::string why_not_;  // method_ null: why the runs are scalar
};

}  // namespace intgrl::sweep
