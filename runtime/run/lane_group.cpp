// The lane group (lane_group.h): fibers for the lanes, one interleaved
// slot array for their steps.
#include "runtime/run/lane_group.h"

#include <algorithm>

#include <boost/context/fiber.hpp>
#include <boost/context/protected_fixedsize_stack.hpp>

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
  bool stepped = false;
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
      hi_(static_cast<std::size_t>(width_)) {}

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
bool LaneGroup::Step(ModelState& model, const Tableau& tableau, double t, double h, double lo, double hi) {
  if (current_ < 0) return false;  // not in one of this group's lanes
  Lane& lane = lanes_[static_cast<std::size_t>(current_)];
  lane.model = &model;
  lane.tableau = &tableau;
  lane.t = t;
  lane.h = h;
  lane.lo = lo;
  lane.hi = hi;
  lane.stepped = false;
  lane.state = Lane::State::Posted;
  lane.group = std::move(lane.group).resume();
  return lane.stepped;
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
    if (lane.state != Lane::State::Posted || lane.stepped) continue;
    const LaneStep& step = StepOf(*lane.tableau);
    if (step.fn != nullptr) StepTogether(*lane.tableau, step);
    lane.stepped = step.fn != nullptr;  // false: the lane steps alone
  }
  for (Lane& lane : lanes_) {
    if (lane.state == Lane::State::Posted) lane.state = Lane::State::Ready;
  }
}

// The steps of every posted lane of `tableau`: their slots into the
// interleaved array, the lane step, the slots back.
void LaneGroup::StepTogether(const Tableau& tableau, const LaneStep& step) {
  const std::size_t w = static_cast<std::size_t>(width_);
  std::vector<int> members;
  for (int i = 0; i < width_; ++i) {
    const Lane& lane = lanes_[static_cast<std::size_t>(i)];
    if (lane.state == Lane::State::Posted && !lane.stepped && lane.tableau == &tableau) members.push_back(i);
  }
  const std::size_t slots = members.empty() ? 0 : lanes_[members[0]].model->program().slot_count;
  if (interleaved_.size() < slots * w) interleaved_.assign(slots * w, 0.0);
  double* vs = interleaved_.data();
  for (int i : members) {
    const Lane& lane = lanes_[static_cast<std::size_t>(i)];
    const double* v = lane.model->slots();
    for (std::uint32_t s : step.slots) vs[s * w + static_cast<std::size_t>(i)] = v[s];
    t_[i] = lane.t;
    h_[i] = lane.h;
    lo_[i] = lane.lo;
    hi_[i] = lane.hi;
  }
  step.fn(vs, t_.data(), h_.data(), lo_.data(), hi_.data());
  const long long stage_evaluations = tableau.stages() - 1;
  for (int i : members) {
    Lane& lane = lanes_[static_cast<std::size_t>(i)];
    double* v = lane.model->slots();
    for (std::uint32_t s : step.written) v[s] = vs[s * w + static_cast<std::size_t>(i)];
    lane.model->CountEvaluations(stage_evaluations);
    lane.stepped = true;
  }
  lane_steps_ += static_cast<long long>(members.size());
  ++group_steps_;
}

}  // namespace intgrl::runtime
