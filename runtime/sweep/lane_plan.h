// Whether a sweep's runs are made in lanes (runtime/run/lane_group.h), and
// how wide: decided once per sweep, before any run.
//
// Lanes are used when a run of the listing steps with a fixed-step
// Runge-Kutta method (RECT, TRAPZ, SIMP, RKSFX, RKSDP, RK5), the JIT is
// there, --tier is not interp and the lane step of its DERIVATIVE can be
// made (no GO TO loop, arrays, blocks with memory, --ibm-float). Otherwise
// the runs are scalar, one at a time per thread, as before, and the plan
// says why.
#pragma once

#include <memory>
#include <string>

#include "intgrl/model.h"
#include "runtime/eval/jit.h"

namespace intgrl::sweep {

struct LanePlan {
  int width = 0;  // runs per lane group; 0: no lanes
  // The native code every run shares (the phases and the lane step).
  std::shared_ptr<runtime::NativeCode> native;
  // For --stats: "lanes: 4 runs per lane group (METHOD RK5)", or
  // "lanes: not used: <why>; runs are scalar".
  std::string description;
};

// `requested`: 0 for the CPU's width (HostLaneWidth), 1 for no lanes, or a
// width.
LanePlan PlanLanes(const Model& model, const RunOptions& base, int requested);

}  // namespace intgrl::sweep
