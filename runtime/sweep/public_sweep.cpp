// intgrl::Sweep (intgrl/sweep.h): the library's face of this folder. The
// axes are parsed by the command line's parsers, the run list, the metrics
// and the threads are the ones `intgrl sweep` uses; this file only checks
// the options as sweep_command.cpp does and collects the rows in memory
// instead of writing them.
#include "intgrl/sweep.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "runtime/sweep/metric.h"
#include "runtime/sweep/progress.h"
#include "runtime/sweep/run_list.h"
#include "runtime/sweep/run_point.h"
#include "runtime/sweep/sweep_axis.h"
#include "runtime/sweep/sweep_runner.h"

namespace intgrl {

struct Sweep::Impl {
  Impl(sweep::RunList list, std::vector<sweep::Metric> metrics, sweep::RunPoint engine)
      : list(std::move(list)), metrics(std::move(metrics)), engine(std::move(engine)) {}
  sweep::RunList list;
  std::vector<sweep::Metric> metrics;
  sweep::RunPoint engine;
  RunLimits per_run;
  int runs_per_point = 1;
  bool keep_going = false;
  std::vector<std::string> swept;
  std::vector<std::string> metric_names;
};

namespace {

// The rows as they come, in RUN order.
class CollectRows : public sweep::RowSink {
 public:
  void Write(const std::vector<sweep::ResultRow>& rows) override {
    for (const sweep::ResultRow& r : rows) out.push_back(SweepRow{r.run, r.listing_run, r.values, r.metrics, r.error});
  }
  std::vector<SweepRow> out;
};

bool ParseAxis(const SweepAxisOption& o, sweep::SweepAxis& axis, std::string& error) {
  bool ok = false;
  switch (o.kind) {
    case SweepAxisOption::Kind::Grid: ok = sweep::ParseGrid(o.text, axis, error, o.option.empty() ? "--grid" : o.option); break;
    case SweepAxisOption::Kind::List: ok = sweep::ParseList(o.text, axis, error, o.option.empty() ? "--list" : o.option); break;
    case SweepAxisOption::Kind::Random:
      ok = sweep::ParseRandom(o.text, axis, error, o.option.empty() ? "--random" : o.option);
      break;
  }
  axis.together = o.together;
  return ok;
}

// The axes, the random options and the fixed values agree (the command
// line's checks, worded without its option names where they differ).
bool ReadAxes(const SweepOptions& o, std::vector<sweep::SweepAxis>& axes, std::string& error) {
  for (const SweepAxisOption& option : o.axes) {
    sweep::SweepAxis axis;
    if (!ParseAxis(option, axis, error)) return false;
    axes.push_back(std::move(axis));
  }
  if (!sweep::CheckAxes(axes, error)) return false;
  if (axes.empty()) {
    error = "nothing to sweep: give a grid, a list or a random axis";
    return false;
  }
  bool random = std::any_of(axes.begin(), axes.end(), [](const auto& a) { return a.kind == sweep::SweepAxis::Kind::Random; });
  if (random && o.samples <= 0) {
    error = "a random axis needs a number of samples (how many points to draw)";
  } else if (!random && o.samples > 0) {
    error = "samples are for random axes: no name is drawn at random";
  } else if (!random && o.latin_hypercube) {
    error = "Latin hypercube sampling is for random axes: no name is drawn at random";
  }
  for (const sweep::SweepAxis& axis : axes) {
    if (error.empty() && o.run.set.count(axis.name) != 0) error = axis.name + " is both set and swept (" + axis.option + ")";
  }
  return error.empty();
}

// The model's own check of the first point's values, as --set's: a swept
// name it cannot set is refused before any run.
bool CheckSweptNames(const Model& model, const SweepOptions& o, const sweep::RunList& list, SweepProblem& problem) {
  RunOptions first = o.run;
  std::vector<double> values = list.Point(0);
  for (std::size_t a = 0; a < values.size(); ++a) first.set[list.axes()[a].name] = values[a];
  std::vector<Diagnostic> refused = model.CheckOptions(first);
  if (!HasErrors(refused)) return true;
  problem.kind = SweepProblem::Kind::Listing;
  problem.diagnostics = std::move(refused);
  problem.message = "the runs cannot start";
  for (const Diagnostic& d : problem.diagnostics) {
    for (const sweep::SweepAxis& axis : list.axes()) {
      if (d.message.rfind("--set " + axis.name + ":", 0) == 0) {
        problem.message = axis.name + " is swept by " + axis.option + "; a swept name must be one that can be set";
      }
    }
  }
  return false;
}

}  // namespace

std::unique_ptr<Sweep> Sweep::Prepare(std::shared_ptr<const Model> model, const SweepOptions& o, SweepProblem& problem) {
  problem = SweepProblem{};
  std::vector<sweep::SweepAxis> axes;
  if (!ReadAxes(o, axes, problem.message)) {
    problem.kind = SweepProblem::Kind::Option;
    return nullptr;
  }
  sweep::RunList list(axes, sweep::RandomOptions{o.samples, o.seed, o.latin_hypercube});
  if (!CheckSweptNames(*model, o, list, problem)) return nullptr;
  int runs_per_point = model->planned_runs();
  if (runs_per_point == 0) {
    problem.kind = SweepProblem::Kind::Listing;
    problem.message = model->name() +
                      " calls RERUN, so how many runs it makes is known only as it runs; a sweep needs it known "
                      "(RUN numbers are fixed before any run)";
    return nullptr;
  }
  std::vector<std::string> taken = {"RUN", "LISTING_RUN", "ERROR"};
  for (const sweep::SweepAxis& axis : axes) taken.push_back(axis.name);
  std::optional<std::vector<sweep::Metric>> metrics =
      sweep::ParseMetrics(o.metrics, taken, *model, problem.diagnostics, o.metric_source);
  if (!metrics) {
    problem.kind = SweepProblem::Kind::Metric;
    problem.message = "the metrics have errors (each is NAME=REDUCER(expression))";
    return nullptr;
  }
  problem.diagnostics.clear();  // warnings only

  RunOptions base = o.run;
  base.limits = RunLimits{};  // RunPoint is given the per-run limits at each run
  auto impl = std::make_unique<Impl>(std::move(list), std::move(*metrics), sweep::RunPoint(model, base, o.lanes));
  impl->per_run = o.run.limits;
  impl->per_run.interrupted = nullptr;
  impl->runs_per_point = runs_per_point;
  impl->keep_going = o.keep_going;
  for (const sweep::SweepAxis& axis : impl->list.axes()) impl->swept.push_back(axis.name);
  for (const sweep::Metric& m : impl->metrics) impl->metric_names.push_back(m.name);
  return std::make_unique<Sweep>(std::move(impl));
}

Sweep::Sweep(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Sweep::~Sweep() = default;

long long Sweep::size() const { return impl_->list.size(); }
int Sweep::runs_per_point() const { return impl_->runs_per_point; }
const std::vector<std::string>& Sweep::swept() const { return impl_->swept; }
const std::vector<std::string>& Sweep::metrics() const { return impl_->metric_names; }
std::vector<double> Sweep::Point(long long index) const { return impl_->list.Point(index); }
std::string Sweep::lanes(int jobs) const {
  return impl_->engine.lanes(sweep::SweepThreads(jobs, static_cast<std::size_t>(size()))).description;
}

SweepResults Sweep::Run(int jobs, const volatile std::sig_atomic_t* interrupted) const {
  std::vector<long long> points(static_cast<std::size_t>(size()));
  std::iota(points.begin(), points.end(), 0LL);
  return RunPoints(points, jobs, interrupted);
}

SweepResults Sweep::RunPoints(const std::vector<long long>& points, int jobs,
                              const volatile std::sig_atomic_t* interrupted) const {
  sweep::SweepSettings settings;
  settings.jobs = std::max(1, jobs);
  settings.keep_going = impl_->keep_going;
  settings.runs_per_point = impl_->runs_per_point;
  settings.per_run = impl_->per_run;
  settings.per_run.interrupted = interrupted;
  settings.interrupted = interrupted;
  std::ostringstream nowhere;
  sweep::Progress progress(nowhere, sweep::Progress::Style::Quiet, 0);
  CollectRows rows;
  sweep::SweepSummary summary = sweep::RunSweep(impl_->list, points, impl_->engine, impl_->metrics, settings, rows, progress);

  SweepResults results;
  results.rows = std::move(rows.out);
  if (summary.interrupted) {
    results.status = RunStatus::Interrupted;
  } else if (summary.stopped_by_failure) {
    results.status = summary.first_failure_status;
  }
  results.failure = summary.first_failure;
  results.failure_diagnostics = std::move(summary.first_failure_diagnostics);
  results.failed_points = summary.failed_points;
  return results;
}

}  // namespace intgrl
