#include "model_binding.h"

#include <pybind11/stl.h>

#include "arrays.h"
#include "diagnostics.h"
#include "intgrl/results.h"
#include "without_gil.h"

namespace py = pybind11;

namespace intgrl::python {
namespace {

Tier ParseTier(const std::string& tier) {
  if (tier == "jit") return Tier::Jit;
  if (tier == "interp") return Tier::Interp;
  return Tier::Auto;
}

py::tuple LoadTuple(LoadResult loaded) {
  py::object model = py::none();
  if (loaded.model) model = py::cast(ModelHandle(loaded.model));
  return py::make_tuple(model, DiagnosticList(loaded.diagnostics), loaded.unreadable);
}

py::dict StatsDict(const RunStats& s) {
  py::dict d;
  d["runs"] = s.runs;
  d["steps"] = s.steps;
  d["evaluations"] = s.evaluations;
  d["events"] = s.events;
  d["finish_stops"] = s.finish_stops;
  d["rejected"] = s.method.rejected;
  d["jacobians"] = s.method.jacobians;
  d["factorizations"] = s.method.factorizations;
  d["newton_iterations"] = s.method.newton_iterations;
  d["newton_failures"] = s.method.newton_failures;
  d["restarts"] = s.method.restarts;
  d["jit_compiled"] = s.jit_compiled;
  d["jit_seconds"] = s.jit_seconds;
  return d;
}

// Moves a run's columns into numpy arrays (no value copied).
py::dict RunDict(RunResult&& r) {
  py::dict d;
  d["run_number"] = r.run_number;
  d["title"] = r.title;
  d["method"] = r.method;
  d["family_name"] = r.family_name;
  d["family_value"] = r.family_value;
  d["print_points"] = BoolArray(r.print_points);
  d["time"] = AdoptColumn(std::move(r.time));
  d["names"] = py::cast(r.names);
  py::list columns;
  for (std::vector<double>& c : r.columns) columns.append(AdoptColumn(std::move(c)));
  d["columns"] = columns;
  return d;
}

}  // namespace

LoadOptions MakeLoadOptions(const LoadArgs& args) {
  LoadOptions o;
  o.dialect = args.dialect == "csmp3"   ? Dialect::Csmp3
              : args.dialect == "dslvs" ? Dialect::DslVs
              : args.dialect == "fst"   ? Dialect::Fst
                                        : Dialect::Auto;
  o.ibm_float = args.ibm_float;
  o.float32 = args.float32;
  o.cols72 = args.cols72;
  o.nstar = args.nstar == "repeat" ? NStar::Repeat : NStar::Increment;
  return o;
}

py::tuple LoadFileBinding(const std::string& path, const LoadArgs& args) {
  LoadResult loaded;
  {
    py::gil_scoped_release release;
    loaded = LoadFile(path, MakeLoadOptions(args));
  }
  return LoadTuple(std::move(loaded));
}

py::tuple LoadStringBinding(const std::string& name, const std::string& text, const LoadArgs& args) {
  LoadResult loaded;
  {
    py::gil_scoped_release release;
    loaded = LoadString(name, text, MakeLoadOptions(args));
  }
  return LoadTuple(std::move(loaded));
}

py::dict RunBinding(const ModelHandle& m, const py::dict& set, const std::string& method, const py::list& vars,
                    const std::string& tier, long long max_steps, double timeout) {
  const Model& model = m.model();
  RunOptions options;
  for (auto item : set) options.set[item.first.cast<std::string>()] = item.second.cast<double>();
  options.method = method;
  options.tier = ParseTier(tier);
  options.limits.max_steps = max_steps;
  options.limits.timeout_seconds = timeout;
  std::vector<OutputVariable> extra;
  for (py::handle v : vars) {
    std::string name = v.cast<std::string>();
    std::uint32_t slot = model.slot(name);
    if (slot == kNoSlot) throw py::key_error(name + " is not a variable of the listing");
    extra.push_back({name, slot});
  }
  ResultsRecorder recorder(std::move(extra));
  RunOutcome outcome;
  RunWithoutGil([&](const volatile std::sig_atomic_t* interrupted) {
    options.limits.interrupted = interrupted;
    outcome = model.Run(options, recorder);
  });
  py::dict out;
  out["status"] = StatusName(outcome.status);
  out["diagnostics"] = DiagnosticList(outcome.diagnostics);
  out["stats"] = StatsDict(outcome.stats);
  py::list runs;
  for (RunResult& r : recorder.take()) runs.append(RunDict(std::move(r)));
  out["runs"] = runs;
  return out;
}

void BindModel(py::module_& m) {
  py::class_<LoadArgs>(m, "LoadArgs", "How to read a listing (the command line's load options).")
      .def(py::init<>())
      .def_readwrite("dialect", &LoadArgs::dialect)
      .def_readwrite("ibm_float", &LoadArgs::ibm_float)
      .def_readwrite("float32", &LoadArgs::float32)
      .def_readwrite("cols72", &LoadArgs::cols72)
      .def_readwrite("nstar", &LoadArgs::nstar);

  py::class_<ModelHandle>(m, "Model", "A compiled listing (immutable; intgrl.Model wraps it).")
      .def_property_readonly("name", [](const ModelHandle& h) { return h.model().name(); })
      .def_property_readonly("diagnostics",
                             [](const ModelHandle& h) { return DiagnosticList(h.model().diagnostics()); })
      .def_property_readonly("parameters", [](const ModelHandle& h) { return h.model().parameters(); })
      .def_property_readonly("variable_names", [](const ModelHandle& h) { return h.model().variable_names(); })
      .def_property_readonly("system_names", [](const ModelHandle& h) { return h.model().system_names(); })
      .def_property_readonly("planned_runs", [](const ModelHandle& h) { return h.model().planned_runs(); })
      .def("check_options",
           [](const ModelHandle& h, const py::dict& set, const std::string& method) {
             RunOptions options;
             for (auto item : set) options.set[item.first.cast<std::string>()] = item.second.cast<double>();
             options.method = method;
             return DiagnosticList(h.model().CheckOptions(options));
           },
           py::arg("set"), py::arg("method"), "The problems these overrides would stop a run with.")
      .def("dump_sorted", [](const ModelHandle& h) { return h.model().DumpSorted(); })
      .def("translator_report", [](const ModelHandle& h) { return h.model().TranslatorReport(); })
      .def("run", &RunBinding, py::arg("set"), py::arg("method"), py::arg("vars"), py::arg("tier"),
           py::arg("max_steps"), py::arg("timeout"),
           "Runs every run of the listing with the GIL released; a dict of the results.");

  m.def("load_file", &LoadFileBinding, py::arg("path"), py::arg("args"),
        "(Model or None, diagnostics, unreadable) for the listing in `path`.");
  m.def("load_string", &LoadStringBinding, py::arg("name"), py::arg("text"), py::arg("args"),
        "(Model or None, diagnostics, unreadable) for the listing `text`, called `name`.");
  m.def("jit_available", &JitAvailable, "Whether this build has the LLVM JIT tier.");
}

}  // namespace intgrl::python
