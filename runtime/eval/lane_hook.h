// A lane group's side of a run's fixed steps (runtime/run/lane_group.h): a
// run made in a lane hands each step of a fixed-step Runge-Kutta method to
// it, to be made together with the other lanes' steps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>

namespace intgrl::runtime {

class ModelState;
struct Tableau;

class LaneHook {
 public:
  // A run's output rows at the ends of steps the group makes for it in one
  // call (Ask::rows).
  class Rows {
   public:
    virtual ~Rows() = default;
    // The row at the end of step k of the call (0: the step asked for, k:
    // Ask::further[k - 1]), the run's slots as the group left them there.
    virtual void Row(std::size_t k) = 0;
  };
  // What a run asks of the group besides the step itself.
  struct Ask {
    // The breakpoint evaluation at the step's end too, at this time (NaN:
    // not asked): TIME = keep_at, KEEP = 1, DYNAMIC and DERIVATIVE, as the
    // run loop's breakpoint makes them (not its fault scan).
    double keep_at = std::numeric_limits<double>::quiet_NaN();
    // With keep_at: the ends of further steps of the same h, each from the
    // end of the one before, with its stage times unclamped and its
    // breakpoint evaluation at its end, that the group may make in the same
    // call, in order: grid points with no event and no FINISH test, at
    // which the run loop would do nothing but the fault scan and maybe
    // write a row (`rows`). The group makes them while no lane's evaluation
    // raises an IEEE flag or leaves a value that is not finite in the slots
    // of `scan`.
    std::span<const double> further;
    // Which of the call's steps (1 + further.size()) end at an output row,
    // and who writes it: the group has `writer` write the row of each step
    // but the call's last, whose row is the run's own after the call.
    // Empty: no step but the last ends at a row.
    std::span<const std::uint8_t> rows;
    Rows* writer = nullptr;
    // What the run's fault scan looks at after a breakpoint evaluation
    // (FaultCheck::Scan::runs): the group scans the same slots of every
    // lane (empty: the run scans alone, and makes no further steps).
    std::span<const std::pair<std::uint32_t, std::uint32_t>> scan;
    // The run's slots are as the group's last step for it left them (no
    // evaluation since): the group need not copy them in again.
    bool slots_unchanged = false;
  };
  // What the group made of a step handed to it.
  struct Done {
    bool stepped = false;  // false: the caller steps alone
    bool kept = false;     // the breakpoint evaluation Ask::keep_at asked for was made ...
    // ... and raised an IEEE flag (fp_flags.h) in some lane of the group:
    // the flags are the thread's, not a lane's.
    bool flags = false;
    // The steps made: 1 + how many of Ask::further (each kept as well).
    int steps = 1;
    // kept, and the group's scan of Ask::scan after the last evaluation
    // found every value finite in every lane, with no flag raised: the run's
    // own scan has nothing to find.
    bool scanned = false;
  };
  virtual ~LaneHook() = default;
  // One step of `tableau` from TIME t over h, the stage times clamped to
  // [lo, hi], as the native step makes it, and what `ask` asks for where
  // the group can make it; the evaluations are counted.
  virtual Done Step(ModelState& model, const Tableau& tableau, double t, double h, double lo, double hi,
                    const Ask& ask) = 0;
  // A run begins its steps in this lane (its INITIAL done, its PARAM values
  // set): what the group holds of the lane's last run is stale.
  virtual void RunStarts() = 0;
};

}  // namespace intgrl::runtime
