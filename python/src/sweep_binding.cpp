// INTERIM (see sweep_binding.h): the points of a sweep run on `jobs`
// threads, each taking the next point from an atomic counter; the results
// are kept by point, so they come back in point order whatever the threads
// did. A failed point stops no other; SIGINT stops them all at their next
// step (without_gil.h).
#include "sweep_binding.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "arrays.h"
#include "diagnostics.h"
#include "intgrl/results.h"
#include "model_binding.h"
#include "without_gil.h"

namespace py = pybind11;

namespace intgrl::python {
namespace {

struct PointOutcome {
  RunOutcome outcome;
  std::vector<RunResult> runs;
};

struct PointJob {
  const Model* model = nullptr;
  RunOptions base;
  std::vector<std::string> names;          // the swept names
  std::vector<std::vector<double>> points; // points[i][k]: names[k] at point i
  std::vector<OutputVariable> record;      // the columns the metrics read
};

void RunOnePoint(const PointJob& job, std::size_t i, const volatile std::sig_atomic_t* interrupted,
                 PointOutcome& out) {
  RunOptions options = job.base;
  options.limits.interrupted = interrupted;
  for (std::size_t k = 0; k < job.names.size(); ++k) options.set[job.names[k]] = job.points[i][k];
  ResultsRecorder recorder(job.record);
  out.outcome = job.model->Run(options, recorder);
  out.runs = recorder.take();
}

void RunPoints(const PointJob& job, int jobs, const volatile std::sig_atomic_t* interrupted,
               std::vector<PointOutcome>& outcomes) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < job.points.size(); i = next++) {
      if (*interrupted) return;
      RunOnePoint(job, i, interrupted, outcomes[i]);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
}

// Per point: (status, diagnostics, [(run_number, time, {name: column})]).
py::list PointsToPython(std::vector<PointOutcome>& outcomes) {
  py::list out;
  for (PointOutcome& p : outcomes) {
    py::list runs;
    for (RunResult& r : p.runs) {
      py::dict columns;
      for (std::size_t j = 0; j < r.names.size(); ++j) columns[py::str(r.names[j])] = AdoptColumn(std::move(r.columns[j]));
      runs.append(py::make_tuple(r.run_number, AdoptColumn(std::move(r.time)), columns));
    }
    out.append(py::make_tuple(StatusName(p.outcome.status), DiagnosticList(p.outcome.diagnostics), runs));
  }
  return out;
}

py::list RunPointsBinding(const ModelHandle& m, const py::dict& set, const std::string& method,
                          const std::string& tier, const std::vector<std::string>& names,
                          const std::vector<std::vector<double>>& points, const std::vector<std::string>& record,
                          int jobs) {
  PointJob job;
  job.model = &m.model();
  for (auto item : set) job.base.set[item.first.cast<std::string>()] = item.second.cast<double>();
  job.base.method = method;
  job.base.tier = tier == "jit" ? Tier::Jit : tier == "interp" ? Tier::Interp : Tier::Auto;
  job.names = names;
  job.points = points;
  for (const std::string& name : record) {
    std::uint32_t slot = job.model->slot(name);
    if (slot == kNoSlot) throw py::key_error(name + " is not a variable of the listing");
    job.record.push_back({name, slot});
  }
  std::vector<PointOutcome> outcomes(points.size());
  int threads = std::max(1, jobs);
  RunWithoutGil([&](const volatile std::sig_atomic_t* interrupted) { RunPoints(job, threads, interrupted, outcomes); });
  return PointsToPython(outcomes);
}

}  // namespace

void BindSweep(py::module_& m) {
  m.def("run_points", &RunPointsBinding, py::arg("model"), py::arg("set"), py::arg("method"), py::arg("tier"),
        py::arg("names"), py::arg("points"), py::arg("record"), py::arg("jobs"),
        "INTERIM (until issue 15's sweep engine): runs the model once per point on `jobs` threads, "
        "without the GIL; per point (status, diagnostics, [(run_number, time, {name: column})]).");
}

}  // namespace intgrl::python
