// W runs of one model at once, one per SIMD lane (docs/performance.md,
// "Lanes").
//
// Each lane is a fiber (Boost.Context) that makes whole runs, as a thread
// would: the run loop, its events, FINISH, output and TERMINAL are the
// scalar code, per lane. Only the fixed steps are made together: a run's
// ExplicitRungeKutta::Step hands its step to the group (LaneHook) and the
// fiber waits; when every lane still running has handed one over, the
// group copies the lanes' slots into one lane-interleaved array, makes all
// their steps in one call of the lane step (NativeCode::LaneStepFor: the
// phases and the step over <W x double>), copies the slots the step wrote
// back and resumes the lanes. A lane whose task has ended (no run left) is masked
// out: its column is not copied back, and the others go on. A step that
// ends at a plain grid point (no event there) asks for the breakpoint
// evaluation too (LaneHook::Ask::keep_at): DYNAMIC and the KEEP = 1
// evaluation are then one more call over the same array (LaneStep::keep),
// and the lane's run loop only scans for faults, tests FINISH and writes
// its output. When the grid points after it have nothing for the run loop
// to do but the scan and maybe a row (no event or FINISH test:
// Ask::further), the group makes those steps too in the same call,
// scanning the lanes' columns for faults after each evaluation as the run
// loops would (LanesFinite), and stops at the first that raises a flag or
// leaves a value not finite, or at the fewest steps any lane asked for; the
// slots stay in the array between them. A step that ends at a lane's output
// row, but for the call's last, has its row written then (Ask::rows: the
// slots copied back, the run's observer called from the group). A lane
// whose slots are as the group last left them (no evaluation since:
// Ask::slots_unchanged) is not copied in again.
//
// Each lane's arithmetic is its scalar step's but for the vector math
// (runtime/eval/vector_math.h), so every run gives the same bits whatever W
// is and whichever lane it is in, and the bits it gives alone where it does
// not depend on SLEEF's functions. One group
// lives on one thread; a sweep's threads each run a group.
#pragma once

#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runtime/eval/model_state.h"

namespace intgrl::runtime {

// The lane width for doubles this CPU has: 8 with AVX-512F, 4 with AVX2
// (or AVX), 2 with SSE2 only. A sweep's default width is chosen from it and
// the thread count (runtime/sweep/lane_plan.h, LaneWidthFor).
int HostLaneWidth();

class LaneGroup final : public LaneHook {
 public:
  // `native`: the compiled code every lane's runs share (its lane steps are
  // compiled at the first step of each method).
  LaneGroup(NativeCode& native, int width);
  ~LaneGroup() override;
  LaneGroup(const LaneGroup&) = delete;
  LaneGroup& operator=(const LaneGroup&) = delete;

  // Runs task(lane) for every lane, each in its own fiber, until all have
  // returned. An exception a task throws is rethrown here, after the others
  // ended.
  void Run(const std::function<void(int lane)>& task);

  Done Step(ModelState& model, const Tableau& tableau, double t, double h, double lo, double hi,
            const Ask& ask) override;
  void RunStarts() override;

  int width() const { return width_; }
  // Lane steps made, and the group steps they were made in (lane_steps /
  // group_steps / width is how full the lanes were).
  long long lane_steps() const { return lane_steps_; }
  long long group_steps() const { return group_steps_; }
  // The lane steps that made the breakpoint evaluation at their end too.
  long long kept_steps() const { return kept_steps_; }
  // The calls of the lane step's function that made the group steps: fewer
  // when a call makes several steps (Ask::further).
  long long group_calls() const { return group_calls_; }
  // Why a method's steps were made alone, once per method: "RK5: ...".
  const std::vector<std::string>& scalar_reasons() const { return scalar_reasons_; }

 private:
  struct Lane;
  const LaneStep& StepOf(const Tableau& tableau);
  void StepPosted();
  void StepTogether(const Tableau& tableau, const LaneStep& step);
  void CopyIn(int lane, const LaneStep& step);
  void CopyBack(int lane, const std::vector<std::uint32_t>& written);
  void FillIdleColumns(const std::vector<int>& members, const std::vector<std::uint32_t>& slots);
  void FillIdleTimes(const std::vector<int>& members);
  void NextFurtherStep(const std::vector<int>& members, std::size_t k);
  void WriteRows(const std::vector<int>& members, const LaneStep& step, std::size_t k);

  NativeCode& native_;
  const int width_;
  std::vector<Lane> lanes_;
  int current_ = -1;  // the lane whose fiber runs
  std::vector<double> interleaved_;  // slot s of lane l at [s*width + l]
  std::vector<double> t_, h_, lo_, hi_, keep_at_;  // the step of each column
  std::vector<std::pair<const Tableau*, const LaneStep*>> steps_;
  long long lane_steps_ = 0;
  long long group_steps_ = 0;
  long long kept_steps_ = 0;
  long long group_calls_ = 0;
  std::vector<int> members_;  // StepTogether's lanes (kept: no allocation per step)
  std::vector<std::string> scalar_reasons_;
};

}  // namespace intgrl::runtime
