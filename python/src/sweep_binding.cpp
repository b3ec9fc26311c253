// The sweep engine for Python: Sweep::Prepare checks the options against the
// model once; Sweep::Run (or RunPoints, for a Dask worker's chunk) runs the
// points without the GIL on the engine's threads, and its rows become one
// numpy array per column (RUN, LISTING_RUN, the swept names, the metrics,
// ERROR), which intgrl/_sweep.py makes a DataFrame of.
#include "sweep_binding.h"

#include <cmath>
#include <memory>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "diagnostics.h"
#include "intgrl/status.h"
#include "intgrl/sweep.h"
#include "model_binding.h"
#include "without_gil.h"

namespace py = pybind11;

namespace intgrl::python {
namespace {

// A prepared sweep, shared by the Python object (and immutable, so several
// Python threads may run it).
struct SweepHandle {
  std::shared_ptr<const Sweep> sweep;
  bool keep_going = false;
};

const char* ProblemName(SweepProblem::Kind kind) {
  switch (kind) {
    case SweepProblem::Kind::None: return "";
    case SweepProblem::Kind::Option: return "option";
    case SweepProblem::Kind::Listing: return "listing";
    case SweepProblem::Kind::Metric: return "metric";
  }
  return "option";
}

SweepAxisOption::Kind AxisKind(const std::string& kind) {
  if (kind == "grid") return SweepAxisOption::Kind::Grid;
  if (kind == "random") return SweepAxisOption::Kind::Random;
  if (kind == "list") return SweepAxisOption::Kind::List;
  throw py::value_error("no axis kind " + kind);
}

struct PrepareArgs {
  // (kind "grid"/"list"/"random", text NAME=..., together, option name for messages)
  std::vector<std::tuple<std::string, std::string, bool, std::string>> axes;
  long long samples = 0;
  std::uint64_t seed = 1;
  bool lhs = false;
  std::vector<std::string> metrics;
  std::string metric_source;
  std::map<std::string, double> set;
  std::string method;
  std::string tier;
  long long max_steps = 0;
  double timeout = 0.0;
  bool keep_going = false;
};

SweepOptions MakeOptions(const PrepareArgs& a) {
  SweepOptions o;
  for (const auto& [kind, text, together, option] : a.axes) o.axes.push_back({AxisKind(kind), text, together, option});
  o.samples = a.samples;
  o.seed = a.seed;
  o.latin_hypercube = a.lhs;
  o.metrics = a.metrics;
  o.metric_source = a.metric_source;
  o.run.set = a.set;
  o.run.method = a.method;
  o.run.tier = a.tier == "jit" ? Tier::Jit : a.tier == "interp" ? Tier::Interp : Tier::Auto;
  o.run.limits.max_steps = a.max_steps;
  o.run.limits.timeout_seconds = a.timeout;
  o.keep_going = a.keep_going;
  return o;
}

// (Sweep or None, problem kind ("" when prepared), message, diagnostics).
py::tuple PrepareBinding(const ModelHandle& m, const PrepareArgs& args) {
  SweepOptions options = MakeOptions(args);
  SweepProblem problem;
  std::unique_ptr<Sweep> sweep = Sweep::Prepare(m.shared(), options, problem);
  py::object handle = py::none();
  if (sweep) handle = py::cast(SweepHandle{std::move(sweep), args.keep_going});
  return py::make_tuple(handle, ProblemName(problem.kind), problem.message, DiagnosticList(problem.diagnostics));
}

template <typename T, typename Value>
py::array_t<T> Column(const std::vector<SweepRow>& rows, Value value) {
  py::array_t<T> column(static_cast<py::ssize_t>(rows.size()));
  T* out = column.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) out[i] = value(rows[i]);
  return column;
}

// The columns in order, {name: array}, and how the sweep ended.
py::dict ResultsDict(const Sweep& sweep, bool keep_going, const SweepResults& r) {
  py::list order;
  py::dict columns;
  auto add = [&](const std::string& name, py::object column) {
    order.append(name);
    columns[py::str(name)] = std::move(column);
  };
  add("RUN", Column<std::int64_t>(r.rows, [](const SweepRow& row) { return row.run; }));
  if (sweep.runs_per_point() > 1) {
    add("LISTING_RUN", Column<std::int64_t>(r.rows, [](const SweepRow& row) { return row.listing_run; }));
  }
  for (std::size_t a = 0; a < sweep.swept().size(); ++a) {
    add(sweep.swept()[a], Column<double>(r.rows, [a](const SweepRow& row) { return row.values[a]; }));
  }
  for (std::size_t k = 0; k < sweep.metrics().size(); ++k) {
    add(sweep.metrics()[k], Column<double>(r.rows, [k](const SweepRow& row) {
          return row.metrics.size() > k && row.metrics[k] ? *row.metrics[k] : std::nan("");
        }));
  }
  if (keep_going) {
    py::list errors;
    for (const SweepRow& row : r.rows) errors.append(row.error);
    add("ERROR", errors);
  }
  py::dict out;
  out["order"] = order;
  out["columns"] = columns;
  out["status"] = StatusName(r.status);
  out["failure"] = r.failure;
  out["diagnostics"] = DiagnosticList(r.failure_diagnostics);
  out["failed_points"] = r.failed_points;
  return out;
}

// Every point (points None) or the points given, on `jobs` threads, without
// the GIL; Ctrl-C stops the runs at their next step.
py::dict RunSweepBinding(const SweepHandle& h, const std::optional<std::vector<long long>>& points, int jobs) {
  for (long long p : points.value_or(std::vector<long long>{})) {
    if (p < 0 || p >= h.sweep->size()) throw py::index_error("no point " + std::to_string(p) + " in this sweep");
  }
  SweepResults results;
  RunWithoutGil([&](const volatile std::sig_atomic_t* interrupted) {
    results = points ? h.sweep->RunPoints(*points, jobs, interrupted) : h.sweep->Run(jobs, interrupted);
  });
  return ResultsDict(*h.sweep, h.keep_going, results);
}

}  // namespace

void BindSweep(py::module_& m) {
  py::class_<PrepareArgs>(m, "SweepArgs", "The options of a sweep, as intgrl/sweep.h's SweepOptions.")
      .def(py::init<>())
      .def_readwrite("axes", &PrepareArgs::axes)
      .def_readwrite("samples", &PrepareArgs::samples)
      .def_readwrite("seed", &PrepareArgs::seed)
      .def_readwrite("lhs", &PrepareArgs::lhs)
      .def_readwrite("metrics", &PrepareArgs::metrics)
      .def_readwrite("metric_source", &PrepareArgs::metric_source)
      .def_readwrite("set", &PrepareArgs::set)
      .def_readwrite("method", &PrepareArgs::method)
      .def_readwrite("tier", &PrepareArgs::tier)
      .def_readwrite("max_steps", &PrepareArgs::max_steps)
      .def_readwrite("timeout", &PrepareArgs::timeout)
      .def_readwrite("keep_going", &PrepareArgs::keep_going);

  py::class_<SweepHandle>(m, "Sweep", "A sweep checked against a model (intgrl/sweep.h), ready to run.")
      .def_property_readonly("size", [](const SweepHandle& h) { return h.sweep->size(); })
      .def_property_readonly("runs_per_point", [](const SweepHandle& h) { return h.sweep->runs_per_point(); })
      .def_property_readonly("swept", [](const SweepHandle& h) { return h.sweep->swept(); })
      .def_property_readonly("metrics", [](const SweepHandle& h) { return h.sweep->metrics(); })
      .def("point", [](const SweepHandle& h, long long i) { return h.sweep->Point(i); }, py::arg("index"),
           "The swept values of point `index` (0-based).")
      .def("lanes", [](const SweepHandle& h, int jobs) { return h.sweep->lanes(jobs); }, py::arg("jobs"),
           "Whether run(points, jobs) makes the runs in lanes, how many per thread, or why not (the width "
           "follows the threads, as the command line's).")
      .def("run", &RunSweepBinding, py::arg("points"), py::arg("jobs"),
           "Runs every point (points=None) or those given, on `jobs` threads without the GIL; a dict: "
           "order (column names), columns ({name: array}), status, failure, diagnostics, failed_points.");

  m.def("prepare_sweep", &PrepareBinding, py::arg("model"), py::arg("args"),
        "(Sweep or None, problem kind ('', 'option', 'listing' or 'metric'), message, diagnostics).");
}

}  // namespace intgrl::python
