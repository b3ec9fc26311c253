// The lane group (lane_group.h): fibers for the lanes, one interleaved
// slot array for their steps.
#include "runtime/run/lane_group.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <boost/context/fiber.hpp>
#include <boost/context/protected_fixedsize_stack.hpp>

#include "runtime/common/fp_flags.h"
#include "runtime/eval/fault_check.h"
#include "runtime/methods/tableau.h"

namespace intgrl::runtime {

namespace context = boost::context;

// A lane's stack: a run's deepest calls (a fault located and reported, a
// CALL DEBUG dump) stay well inside it; the guard page below it turns an
// overflow into a crash at once instead of a corruption.
constexpr std::size_t kLaneStack = std::size_t{1} << 20;

struct LaneGroup::Lane {
  enum class State { Ready, Posted, Done };
  State state = State::Ready;
  context::fiber fiber;  // the lane, while the group runs
  context::fiber group;  // the group, while the lane runs
  std::exception_ptr error;
  // The step handed over, and whether the group made it.
  ModelState* model = nullptr;
  const Tableau* tableau = nullptr;
  double t = 0.0, h = 0.0, lo = 0.0, hi = 0.0;
  LaneHook::Ask ask;
  LaneHook::Done done;
  // The lane's column of the interleaved array holds its run's values of
  // the slots that do not vary within a run (LaneStep::varying) ...
  bool column_current = false;
  // ... and of all the slots the step reads, as the group last copied them
  // back to the run (no step went on over the column since).
  bool column_mirrors = false;
  // What a row the group had the run write threw (Ask::writer): the lane
  // rethrows it once resumed, and writes no more rows meanwhile.
  std::exception_ptr row_error;
};

int HostLaneWidth() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return 8;
  if (__builtin_cpu_supports("avx2") || __builtin_cpu_supports("avx")) return 4;
  return 2;
#else
  return 2;
#endif
}

LaneGroup::LaneGroup(NativeCode& native, int width)
    : native_(native),
      width_(std::max(1, width)),
      t_(static_cast<std::size_t>(width_)),
      h_(static_cast<std::size_t>(width_)),
      lo_(static_cast<std::size_t>(width_)),
      hi_(static_cast<std::size_t>(width_)),
      keep_at_(static_cast<std::size_t>(width_)) {}

LaneGroup::~LaneGroup() = default;

void LaneGroup::Run(const std::function<void(int lane)>& task) {
  lanes_.clear();
  lanes_.resize(static_cast<std::size_t>(width_));
  for (int i = 0; i < width_; ++i) {
    lanes_[i].fiber = context::fiber(std::allocator_arg, context::protected_fixedsize_stack(kLaneStack),
                                     [this, i, &task](context::fiber&& group) {
                                       Lane& lane = lanes_[i];
                                       lane.group = std::move(group);
                                       try {
                                         task(i);
                                       } catch (...) {
                                         lane.error = std::current_exception();
                                       }
                                       lane.state = Lane::State::Done;
                                       return std::move(lane.group);
                                     });
  }
  for (;;) {
    for (int i = 0; i < width_; ++i) {
      if (lanes_[i].state != Lane::State::Ready) continue;
      current_ = i;
      lanes_[i].fiber = std::move(lanes_[i].fiber).resume();
    }
    current_ = -1;
    const bool all_done =
        std::all_of(lanes_.begin(), lanes_.end(), [](const Lane& l) { return l.state == Lane::State::Done; });
    if (all_done) break;
    StepPosted();
  }
  for (Lane& lane : lanes_) {
    if (lane.error) std::rethrow_exception(lane.error);
  }
}

// Called in lane current_'s fiber: hands the step over and waits for the
// group to make it.
LaneHook::Done LaneGroup::Step(ModelState& model, const Tableau& tableau, double t, double h, double lo, double hi,
                               const Ask& ask) {
  if (current_ < 0) return {};  // not in one of this group's lanes
  Lane& lane = lanes_[static_cast<std::size_t>(current_)];
  lane.model = &model;
  lane.tableau = &tableau;
  lane.t = t;
  lane.h = h;
  lane.lo = lo;
  lane.hi = hi;
  lane.ask = ask;
  lane.done = {};
  lane.state = Lane::State::Posted;
  lane.group = std::move(lane.group).resume();
  if (lane.row_error) std::rethrow_exception(std::exchange(lane.row_error, nullptr));
  return lane.done;
}

void LaneGroup::RunStarts() {
  if (current_ >= 0) lanes_[static_cast<std::size_t>(current_)].column_current = false;
}

const LaneStep& LaneGroup::StepOf(const Tableau& tableau) {
  for (const auto& [t, step] : steps_) {
    if (t == &tableau) return *step;
  }
  const LaneStep& step = native_.LaneStepFor(tableau, width_);
  if (step.fn == nullptr) scalar_reasons_.push_back(std::string(tableau.name) + ": " + step.why_not);
  steps_.emplace_back(&tableau, &step);
  return step;
}

// Every lane is Posted or Done: the posted steps, those of one method
// together, then the lanes are Ready again.
void LaneGroup::StepPosted() {
  for (Lane& lane : lanes_) {
    if (lane.state != Lane::State::Posted || lane.done.stepped) continue;
    const LaneStep& step = StepOf(*lane.tableau);
    if (step.fn != nullptr) StepTogether(*lane.tableau, step);
    lane.done.stepped = step.fn != nullptr;  // false: the lane steps alone
  }
  for (Lane& lane : lanes_) {
    if (lane.state == Lane::State::Posted) lane.state = Lane::State::Ready;
  }
}

// The steps of every posted lane of `tableau`: their slots into the
// interleaved array, the lane step, then the breakpoint evaluation if a
// lane asked for it, the further steps every lane asked for while the
// scan finds nothing, the slots back.
void LaneGroup::StepTogether(const Tableau& tableau, const LaneStep& step) {
  const std::size_t w = static_cast<std::size_t>(width_);
  std::vector<int>& members = members_;
  members.clear();
  bool keep = false;      // some member asked for its breakpoint evaluation
  bool scan = true;       // every member did, and gave its fault scan
  std::size_t further = SIZE_MAX;  // the further steps every member asked for
  for (int i = 0; i < width_; ++i) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    if (lane.state == Lane::State::Posted && !lane.done.stepped && lane.tableau == &tableau) {
      members.push_back(i);
      const bool asks = !std::isnan(lane.ask.keep_at);
      keep = keep || asks;
      scan = scan && asks && !lane.ask.scan.empty();
      further = std::min(further, lane.ask.further.size());
    } else {
      lane.column_mirrors = false;  // the steps below go on over its column
    }
  }
  if (members.empty()) return;
  keep = keep && step.keep != nullptr;
  scan = scan && keep;
  const std::size_t steps = scan ? 1 + further : 1;
  const std::size_t slots = lanes_[members[0]].model->program().slot_count;
  if (interleaved_.size() < slots * w) {
    interleaved_.assign(slots * w, 0.0);
    for (Lane& lane : lanes_) lane.column_current = false;
  }
  double* vs = interleaved_.data();
  for (int i : members) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    CopyIn(i, step);
    t_[i] = lane.t;
    h_[i] = lane.h;
    lo_[i] = lane.lo;
    hi_[i] = lane.hi;
    keep_at_[i] = std::isnan(lane.ask.keep_at) ? lane.t + lane.h : lane.ask.keep_at;
  }
  if (keep) FillIdleColumns(members, step.slots);
  // The lanes' runs are of one program (the group's native code), so they
  // scan the same slots.
  const auto scanned = lanes_[static_cast<std::size_t>(members[0])].ask.scan;
  bool flags = false;
  bool clean = false;  // the last evaluation raised no flag and left every scanned value finite
  std::size_t made = 0;
  while (made < steps) {
    if (made > 0) NextFurtherStep(members, made);
    step.fn(vs, t_.data(), h_.data(), lo_.data(), hi_.data());
    if (keep) {
      // A member that did not ask gets its step alone, before the evaluation.
      for (int i : members) {
        Lane& lane = lanes_[static_cast<std::size_t>(i)];
        if (std::isnan(lane.ask.keep_at)) CopyBack(i, step.written);
      }
      fp_flags::Clear();
      step.keep(vs, keep_at_.data());
      flags = fp_flags::Raised();
    }
    ++made;
    clean = scan && !flags && LanesFinite(vs, w, scanned);
    if (!clean) break;
    // A step is made after this one: its row, if it has one, is the group's.
    if (made < steps) WriteRows(members, step, made - 1);
  }
  const long long stage_evaluations = tableau.stages() - 1;
  const int made_steps = static_cast<int>(made);
  for (int i : members) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    const bool kept = keep && !std::isnan(lane.ask.keep_at);
    if (kept) {
      CopyBack(i, step.keep_written);
    } else if (!keep) {
      CopyBack(i, step.written);
    }
    // Copied back before the evaluation, which then went on over its column.
    lane.column_mirrors = kept || !keep;
    lane.model->CountEvaluations((stage_evaluations + (kept ? 1 : 0)) * made_steps);
    lane.done = {true, kept, kept && flags, made_steps, kept && clean};
    kept_steps_ += kept ? made_steps : 0;
  }
  lane_steps_ += static_cast<long long>(members.size()) * made_steps;
  group_steps_ += made_steps;
  ++group_calls_;
}

// Lane i's slots into its column: none when the column holds what the
// group last copied back and the run has not changed them since, else
// those that do not vary within a run once per run and the others at
// every step.
void LaneGroup::CopyIn(int i, const LaneStep& step) {
  Lane& lane = lanes_[static_cast<std::size_t>(i)];
  if (lane.column_current && lane.column_mirrors && lane.ask.slots_unchanged) return;
  const std::size_t w = static_cast<std::size_t>(width_);
  double* vs = interleaved_.data();
  const double* v = lane.model->slots();
  const std::vector<std::uint32_t>& copied = lane.column_current ? step.varying : step.slots;
  for (std::uint32_t s : copied) vs[s * w + static_cast<std::size_t>(i)] = v[s];
  lane.column_current = true;
}

// The rows at the end of step k of the call, for the members that have one
// there: their slots back, then the run writes it (Ask::writer).
void LaneGroup::WriteRows(const std::vector<int>& members, const LaneStep& step, std::size_t k) {
  for (int i : members) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    if (k >= lane.ask.rows.size() || lane.ask.rows[k] == 0 || lane.row_error) continue;
    CopyBack(i, step.keep_written);
    try {
      lane.ask.writer->Row(k);
    } catch (...) {
      lane.row_error = std::current_exception();
    }
  }
}

// The members' k-th step of Ask::further: from where the last one ended,
// its stage times unclamped.
void LaneGroup::NextFurtherStep(const std::vector<int>& members, std::size_t k) {
  for (int i : members) {
    const Lane& lane = lanes_[static_cast<std::size_t>(i)];
    t_[i] = keep_at_[i];
    lo_[i] = -std::numeric_limits<double>::infinity();
    hi_[i] = std::numeric_limits<double>::infinity();
    keep_at_[i] = lane.ask.further[k - 1];
  }
  FillIdleTimes(members);
}

// The slots `written` of lane i's column back into its run's slots.
void LaneGroup::CopyBack(int i, const std::vector<std::uint32_t>& written) {
  const std::size_t w = static_cast<std::size_t>(width_);
  const double* vs = interleaved_.data();
  double* v = lanes_[static_cast<std::size_t>(i)].model->slots();
  for (std::uint32_t s : written) v[s] = vs[s * w + static_cast<std::size_t>(i)];
}

namespace {

// Calls idle(i) for each column i of the `width` that is not one of
// `members` (ascending): the lanes not stepping now.
template <typename Idle>
void ForEachIdleColumn(const std::vector<int>& members, int width, Idle idle) {
  if (members.size() == static_cast<std::size_t>(width)) return;
  std::size_t next = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(width); ++i) {
    if (next < members.size() && static_cast<std::size_t>(members[next]) == i) {
      ++next;
    } else {
      idle(i);
    }
  }
}

}  // namespace

// The columns of the lanes not stepping now (ended, or of another method)
// hold what their last step left, or zeros: a breakpoint evaluation of those
// may raise IEEE flags (0/0 where a branch the lane does not take divides)
// that the members would then each replay. They get the first member's
// column, which raises what that member raises.
void LaneGroup::FillIdleColumns(const std::vector<int>& members, const std::vector<std::uint32_t>& slots) {
  const std::size_t w = static_cast<std::size_t>(width_);
  double* vs = interleaved_.data();
  const std::size_t from = static_cast<std::size_t>(members[0]);
  ForEachIdleColumn(members, width_, [&](std::size_t i) {
    for (std::uint32_t s : slots) vs[s * w + i] = vs[s * w + from];
    lanes_[i].column_current = false;  // now another lane's values
  });
  FillIdleTimes(members);
}

// The columns not stepping now step as the first member does.
void LaneGroup::FillIdleTimes(const std::vector<int>& members) {
  const std::size_t from = static_cast<std::size_t>(members[0]);
  ForEachIdleColumn(members, width_, [&](std::size_t i) {
    t_[i] = t_[from];
    h_[i] = h_[from];
    lo_[i] = lo_[from];
    hi_[i] = hi_[from];
    keep_at_[i] = keep_at_[from];
  });
}

}  // namespace intgrl::runtime
